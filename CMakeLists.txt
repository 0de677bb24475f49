cmake_minimum_required(VERSION 3.25)
# C is enabled as well as CXX: FindHDF5 needs it.
project(veridem VERSION 0.1.0 LANGUAGES C CXX)

option(VERIDEM_BUILD_TESTS "Build the test suite" ON)
option(VERIDEM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(VERIDEM_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(VERIDEM_UNITY_BUILD "Compile each test program and the CLI as one translation unit (docs/building.md)" ON)
option(VERIDEM_FUZZ "Configure the libFuzzer targets of tests/fuzz (clang only; scripts/fuzz)" OFF)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# gnu++20, not strict c++20: libstdc++ only treats __float128 as a floating-point
# type with GNU extensions on (std::numeric_limits, Boost.Math, Eigen need that).
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS ON)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

include(cmake/dependencies.cmake)
include(cmake/compiler_flags.cmake)
include(cmake/precompiled_headers.cmake)

add_subdirectory(reference)
add_subdirectory(golden/cpp)
add_subdirectory(src)

if(VERIDEM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VERIDEM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(VERIDEM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "VERIDEM_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_subdirectory(tests/fuzz)
endif()
