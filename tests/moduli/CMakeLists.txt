# The moduli: the Hessian (linear-response) route, the probe route, and the
# two against each other and against the exact lattice constants.
# Tolerances are derived next to each assertion.
function(veridem_moduli_test name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${name} PRIVATE veridem_core veridem_reference rapidcheck_gtest rapidcheck GTest::gtest_main)
  veridem_precompile(${name} TESTS)
  gtest_discover_tests(${name} PROPERTIES LABELS default ENVIRONMENT "RC_PARAMS=seed=20261213 max_success=100"
                       DISCOVERY_TIMEOUT 60)
endfunction()

veridem_moduli_test(hessian_tests test_lattice.cpp test_hessian_route.cpp test_prestrained_lattice.cpp test_hcp_lattice.cpp
                    test_hertz_lattice.cpp)

# The probe tests share one relaxed random packing, made once per test run by
# `veridem run` (the fixture moduli_packing), so each test process reads it
# instead of preparing its own.
set(VERIDEM_PACKING_FILE ${CMAKE_CURRENT_BINARY_DIR}/packing-128.h5)
add_test(NAME moduli_packing COMMAND veridem run ${CMAKE_CURRENT_SOURCE_DIR}/packing-128.toml -o ${VERIDEM_PACKING_FILE} -q)
set_tests_properties(moduli_packing PROPERTIES FIXTURES_SETUP moduli_packing LABELS default)
add_executable(probe_tests test_probe_route.cpp test_probe_contacts.cpp test_fire.cpp test_sorted_probe.cpp)
target_include_directories(probe_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(probe_tests PRIVATE VERIDEM_PACKING_FILE="${VERIDEM_PACKING_FILE}")
target_link_libraries(probe_tests PRIVATE veridem_core veridem_reference GTest::gtest_main)
veridem_precompile(probe_tests TESTS)
gtest_discover_tests(probe_tests PROPERTIES LABELS default FIXTURES_REQUIRED moduli_packing DISCOVERY_TIMEOUT 60)

# FIRE against the damped relaxation on the same packing (slow: the damped probe).
add_executable(fire_vs_damped_tests test_fire_vs_damped.cpp)
target_include_directories(fire_vs_damped_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(fire_vs_damped_tests PRIVATE VERIDEM_PACKING_FILE="${VERIDEM_PACKING_FILE}")
target_link_libraries(fire_vs_damped_tests PRIVATE veridem_core GTest::gtest_main)
veridem_precompile(fire_vs_damped_tests TESTS)
gtest_discover_tests(fire_vs_damped_tests PROPERTIES LABELS slow FIXTURES_REQUIRED moduli_packing DISCOVERY_TIMEOUT 60)

# The solve routes of the Hessian route on the same packing.
add_executable(solver_tests test_stiffness_solve.cpp)
target_include_directories(solver_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(solver_tests PRIVATE VERIDEM_PACKING_FILE="${VERIDEM_PACKING_FILE}")
target_link_libraries(solver_tests PRIVATE veridem_core GTest::gtest_main)
veridem_precompile(solver_tests TESTS)
gtest_discover_tests(solver_tests PROPERTIES LABELS default FIXTURES_REQUIRED moduli_packing DISCOVERY_TIMEOUT 60)
