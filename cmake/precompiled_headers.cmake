# Precompiled headers: the third-party headers nearly every file includes
# (Boost.Multiprecision, Eigen, GoogleTest, rapidcheck) are parsed once per
# kind of target, not once per file (docs/building.md).  The lists hold
# third-party headers only, so that editing a veridem header does not rebuild
# a precompiled header, and so that reference/ (which must not include src/)
# can use them too.
#
#   veridem_precompile(target NUMERIC)     Boost.Multiprecision and Eigen
#   veridem_precompile(target TESTS)       and GoogleTest
#   veridem_precompile(target PROPERTIES)  and GoogleTest and rapidcheck
#
# The first target of a kind builds the precompiled header; the others reuse
# it (all veridem targets compile with the same flags, cmake/compiler_flags.cmake).
set(VERIDEM_NUMERIC_HEADERS
    <algorithm> <cmath> <string> <vector>
    <boost/math/constants/constants.hpp> <boost/multiprecision/cpp_bin_float.hpp>
    <boost/multiprecision/float128.hpp> <Eigen/Core> <boost/multiprecision/eigen.hpp>)

function(veridem_precompile target kind)
  get_property(donor GLOBAL PROPERTY VERIDEM_PCH_${kind})
  if(donor)
    target_precompile_headers(${target} REUSE_FROM ${donor})
    return()
  endif()
  set(headers ${VERIDEM_NUMERIC_HEADERS})
  if(kind STREQUAL "TESTS" OR kind STREQUAL "PROPERTIES")
    list(APPEND headers <gtest/gtest.h>)
  endif()
  if(kind STREQUAL "PROPERTIES")
    list(APPEND headers <rapidcheck.h> <rapidcheck/gtest.h>)
  endif()
  target_precompile_headers(${target} PRIVATE ${headers})
  set_property(GLOBAL PROPERTY VERIDEM_PCH_${kind} ${target})
endfunction()
