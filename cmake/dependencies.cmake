# Every dependency comes from Debian's archive (scripts/install-deps.sh) and is
# used through its imported target.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)          # Eigen3::Eigen
find_package(Boost 1.74 REQUIRED CONFIG)             # Boost::headers (Multiprecision, Math)
find_package(HDF5 1.10 REQUIRED COMPONENTS C)        # HDF5::HDF5
find_package(tomlplusplus 3 REQUIRED)                # tomlplusplus::tomlplusplus
find_package(CLI11 2 REQUIRED CONFIG)                # CLI11::CLI11
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)   # OpenSSL::Crypto (sha256 of golden files)

# CHOLMOD (libsuitesparse-dev; Debian 12's SuiteSparse 5 ships no CMake
# package): the supernodal Cholesky of the Hessian route (moduli/cholmod_factor.hpp).
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
add_library(veridem_cholmod INTERFACE IMPORTED)
target_include_directories(veridem_cholmod SYSTEM INTERFACE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(veridem_cholmod INTERFACE ${CHOLMOD_LIBRARY})

if(VERIDEM_BUILD_TESTS)
  find_package(GTest 1.12 REQUIRED)                  # GTest::gtest_main
  find_package(rapidcheck REQUIRED CONFIG)           # rapidcheck, rapidcheck_gtest (no version file)
  include(GoogleTest)
endif()
if(VERIDEM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)                   # benchmark::benchmark
endif()
