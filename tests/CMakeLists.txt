# Test suites (docs/verification.md maps each claim to its test).
#   ctest -L default   the suite CI runs (under 15 minutes on 2 cores)
#   ctest -L slow      longer checks, run by scripts/run-tests --all
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/reference/CMakeLists.txt)  # TEMP until the reference tests land
  add_subdirectory(reference)
endif()
add_subdirectory(unit)
add_subdirectory(property)
add_subdirectory(cli)
