# Precompiled headers: the third-party headers nearly every file includes
# (Boost.Multiprecision, Eigen, GoogleTest) are parsed once per target, not
# once per file.  Parsing them costs about 7 s of each file's compile on the
# project's machine (docs/building.md); loading the precompiled form, well
# under 1 s.  The list holds third-party headers only, so that editing a
# veridem header does not rebuild a precompiled header, and so that
# reference/ (which must not include src/) can use it too.
#
#   veridem_precompile(target)             the numeric headers
#   veridem_precompile(target TESTS)       and GoogleTest
#   veridem_precompile(target PROPERTIES)  and GoogleTest and rapidcheck
set(VERIDEM_NUMERIC_HEADERS
    <algorithm> <cmath> <string> <vector>
    <boost/math/constants/constants.hpp> <boost/multiprecision/cpp_bin_float.hpp>
    <boost/multiprecision/float128.hpp> <Eigen/Core> <boost/multiprecision/eigen.hpp>)

function(veridem_precompile target)
  set(headers ${VERIDEM_NUMERIC_HEADERS})
  if("TESTS" IN_LIST ARGN OR "PROPERTIES" IN_LIST ARGN)
    list(APPEND headers <gtest/gtest.h>)
  endif()
  if("PROPERTIES" IN_LIST ARGN)
    list(APPEND headers <rapidcheck.h> <rapidcheck/gtest.h>)
  endif()
  target_precompile_headers(${target} PRIVATE ${headers})
endfunction()
