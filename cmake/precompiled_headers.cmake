# Precompiled headers: the third-party headers nearly every file includes
# (Boost.Multiprecision, Eigen, GoogleTest, rapidcheck) are parsed once per
# kind of target, not once per file (docs/building.md).  The lists hold
# third-party headers only, so that editing a veridem header does not rebuild
# a precompiled header, and so that reference/ (which must not include src/)
# can use them too.
#
#   veridem_precompile(target NUMERIC)  Boost.Multiprecision and Eigen
#   veridem_precompile(target TESTS)    and GoogleTest and rapidcheck
#
# Each kind's precompiled header is built once, by a small object library of
# its own (veridem_pch_<kind>) that has only the flags every user shares, and
# the targets reuse it: GCC refuses a precompiled header made with a macro
# the using file does not define (e.g. a test's VERIDEM_SOURCE_DIR).  One
# header serves every test program, with or without properties: a second
# kind without rapidcheck is a second header to build (docs/building.md).
set(VERIDEM_NUMERIC_HEADERS
    <algorithm> <cmath> <string> <vector>
    <boost/math/constants/constants.hpp> <boost/multiprecision/cpp_bin_float.hpp>
    <boost/multiprecision/float128.hpp> <Eigen/Core> <boost/multiprecision/eigen.hpp>)

function(veridem_precompile target kind)
  set(donor veridem_pch_${kind})
  if(NOT TARGET ${donor})
    add_library(${donor} OBJECT ${PROJECT_SOURCE_DIR}/cmake/pch_anchor.cpp)
    target_link_libraries(${donor} PRIVATE veridem_flags Eigen3::Eigen Boost::headers)
    set(headers ${VERIDEM_NUMERIC_HEADERS})
    if(kind STREQUAL "TESTS")
      target_link_libraries(${donor} PRIVATE GTest::gtest rapidcheck)
      list(APPEND headers <gtest/gtest.h> <rapidcheck.h> <rapidcheck/gtest.h>)
    endif()
    target_precompile_headers(${donor} PRIVATE ${headers})
  endif()
  if(kind STREQUAL "TESTS")
    target_link_libraries(${target} PRIVATE rapidcheck)  # the shared header includes it
  endif()
  target_precompile_headers(${target} REUSE_FROM ${donor})
endfunction()
