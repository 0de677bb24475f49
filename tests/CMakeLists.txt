# Test suites (docs/verification.md maps each claim to its test).
#   ctest -L default   the suite CI runs (under 15 minutes on 2 cores)
#   ctest -L slow      longer checks, run by scripts/run-tests --all
# Each test program compiles as one translation unit (docs/building.md,
# "Unity builds"): its files share one parse of the headers and one copy of
# every template they instantiate.  Each file keeps its helpers in a
# namespace named after it, so that the files do not collide.
set(CMAKE_UNITY_BUILD ${VERIDEM_UNITY_BUILD})
set(CMAKE_UNITY_BUILD_BATCH_SIZE 0)

# In Release the test programs compile at -O1, the library they link at -O3
# (docs/building.md, point 7): the physics a test runs at length is the
# library's, and at -O1 the tests compile in about a quarter less time.  The
# results are the same bit for bit (-ffp-contract=off,
# cmake/compiler_flags.cmake).  This also reaches the tests' precompiled
# header, made in tests/reference: with a header made at -O3, a test program
# compiled at -O1 took as long as at -O3.
add_compile_options($<$<CONFIG:Release>:-O1>)

add_subdirectory(reference)
add_subdirectory(unit)
add_subdirectory(property)
add_subdirectory(physics)
add_subdirectory(moduli)
add_subdirectory(cli)
add_subdirectory(golden)
add_subdirectory(hard)

# Studies: whole-protocol checks that take tens of minutes (label slow).
add_test(NAME rate_halving COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/studies/rate_halving.py $<TARGET_FILE:veridem>
                                   ${CMAKE_BINARY_DIR}/studies/rate_halving)
set_tests_properties(rate_halving PROPERTIES LABELS slow TIMEOUT 3600)

# Every planted bug of scripts/mutations.py still applies exactly once, so the
# mutation check (docs/verification.md) cannot rot unnoticed.
add_test(NAME mutation_catalogue COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/mutation-check --validate)
set_tests_properties(mutation_catalogue PROPERTIES LABELS default)

# The includes of src/veridem point down the layers of docs/layers.md.
add_test(NAME layers COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check-layers)
set_tests_properties(layers PROPERTIES LABELS default)

# What the fuzzers found (tests/fuzz/regressions/, scripts/fuzz) stays refused
# cleanly by the normal build.
add_test(NAME fuzz_regressions COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/fuzz/test_regressions.py $<TARGET_FILE:veridem>)
set_tests_properties(fuzz_regressions PROPERTIES LABELS default)
if(VERIDEM_SANITIZE)
  # Its inputs make HDF5 itself copy past its heap, crash or ask for 5e18 bytes
  # (docs/hard-cases.md, "Fuzzing").  Under ASan those stay what they are in
  # the normal build (a failed allocation, a SIGSEGV the child process
  # reports), not ASan reports of HDF5's bugs (tests/fuzz/asan.supp).
  set_tests_properties(fuzz_regressions PROPERTIES ENVIRONMENT
    "ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1:handle_segv=0:suppressions=${PROJECT_SOURCE_DIR}/tests/fuzz/asan.supp")
endif()
