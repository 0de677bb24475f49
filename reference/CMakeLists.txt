# veridem_reference: closed-form predictions that the simulator is tested
# against. Independent of src/ by design: nothing here may include or link
# anything from src/.  Header-only but for the exact two-body collision,
# compiled once here (two_body_collision.cpp) instead of in every file that
# uses it (docs/building.md).
add_library(veridem_reference STATIC two_body_collision.cpp)
target_include_directories(veridem_reference PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(veridem_reference PUBLIC Eigen3::Eigen Boost::headers)
# GNU extensions (gnu++20) are needed for __float128 / boost float128.
target_compile_features(veridem_reference PUBLIC cxx_std_20)
if(TARGET veridem_flags)  # the project's warning and -ffp-contract=off flags (build flags, not src/ code)
  target_link_libraries(veridem_reference PRIVATE veridem_flags)
  veridem_precompile(veridem_reference NUMERIC)
endif()
