# veridem_reference: header-only closed-form predictions that the simulator is
# tested against. Independent of src/ by design: nothing here may include or
# link anything from src/.
add_library(veridem_reference INTERFACE)
target_include_directories(veridem_reference INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(veridem_reference INTERFACE Eigen3::Eigen Boost::headers)
# GNU extensions (gnu++20) are needed for __float128 / boost float128.
target_compile_features(veridem_reference INTERFACE cxx_std_20)
