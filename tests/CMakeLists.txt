# Test suites (docs/verification.md maps each claim to its test).
#   ctest -L default   the suite CI runs (under 15 minutes on 2 cores)
#   ctest -L slow      longer checks, run by scripts/run-tests --all
add_subdirectory(reference)
add_subdirectory(unit)
add_subdirectory(property)
add_subdirectory(physics)
add_subdirectory(moduli)
add_subdirectory(cli)
