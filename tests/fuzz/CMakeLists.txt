# libFuzzer targets (docs/hard-cases.md, "Fuzzing"): configured only with
# -DVERIDEM_FUZZ=ON and clang, built and run by scripts/fuzz.  Each target
# compiles the sources it reads with the fuzzer's instrumentation, ASan and
# UBSan, so nothing of the normal build is reused.
# Boost's float128 includes GCC's quadmath.h, which clang does not ship: link
# just that header (and the one it includes) from GCC's directory, not the
# whole directory, whose intrinsics headers are GCC's own.
set(quadmath_include ${CMAKE_CURRENT_BINARY_DIR}/quadmath-include)
foreach(header quadmath.h quadmath_weak.h)
  execute_process(COMMAND gcc -print-file-name=include/${header} OUTPUT_VARIABLE path OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT EXISTS ${path})
    message(FATAL_ERROR "VERIDEM_FUZZ: GCC's ${header} not found (gcc -print-file-name gave '${path}')")
  endif()
  file(MAKE_DIRECTORY ${quadmath_include})
  file(CREATE_LINK ${path} ${quadmath_include}/${header} SYMBOLIC)
endforeach()

set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

add_executable(fuzz_scene fuzz_scene.cpp
  ${PROJECT_SOURCE_DIR}/src/veridem/scene/load_scene.cpp
  ${PROJECT_SOURCE_DIR}/src/veridem/scene/nearest_name.cpp
  ${PROJECT_SOURCE_DIR}/src/veridem/contact/law_registry.cpp
  ${PROJECT_SOURCE_DIR}/src/veridem/precision.cpp)
target_include_directories(fuzz_scene PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_include_directories(fuzz_scene SYSTEM PRIVATE ${quadmath_include})
target_link_libraries(fuzz_scene PRIVATE veridem_flags Eigen3::Eigen Boost::headers tomlplusplus::tomlplusplus quadmath)
target_compile_options(fuzz_scene PRIVATE ${fuzz_flags})
target_link_options(fuzz_scene PRIVATE ${fuzz_flags})

add_executable(fuzz_candidate fuzz_candidate.cpp)
target_compile_definitions(fuzz_candidate PRIVATE VERIDEM_GOLDEN_DIRECTORY="${PROJECT_SOURCE_DIR}/golden/v1")
target_link_libraries(fuzz_candidate PRIVATE veridem_golden::veridem_golden)
target_compile_options(fuzz_candidate PRIVATE ${fuzz_flags})
target_link_options(fuzz_candidate PRIVATE ${fuzz_flags})

add_executable(fuzz_run_file fuzz_run_file.cpp
  ${PROJECT_SOURCE_DIR}/src/veridem/io/h5_file.cpp
  ${PROJECT_SOURCE_DIR}/src/veridem/scene/load_scene.cpp
  ${PROJECT_SOURCE_DIR}/src/veridem/scene/nearest_name.cpp
  ${PROJECT_SOURCE_DIR}/src/veridem/contact/law_registry.cpp
  ${PROJECT_SOURCE_DIR}/src/veridem/precision.cpp)
target_compile_definitions(fuzz_run_file PRIVATE VERIDEM_RUN_SEED_SCENE="${CMAKE_CURRENT_SOURCE_DIR}/run-seeds/scene.toml")
target_include_directories(fuzz_run_file PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_include_directories(fuzz_run_file SYSTEM PRIVATE ${quadmath_include})
target_link_libraries(fuzz_run_file PRIVATE veridem_flags Eigen3::Eigen Boost::headers tomlplusplus::tomlplusplus HDF5::HDF5 quadmath)
target_compile_options(fuzz_run_file PRIVATE ${fuzz_flags})
target_link_options(fuzz_run_file PRIVATE ${fuzz_flags})
