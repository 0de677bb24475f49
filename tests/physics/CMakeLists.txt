# Physics property tests: energy, stress, invariance, fabric (docs/model.md).
# Every tolerance is derived in a comment next to its assertion, from the
# round-off of the precision or the integrator's order in dt.
add_executable(physics_tests
  test_energy.cpp
  test_energy_deforming_box.cpp
  test_stress.cpp
  test_invariance.cpp
  test_fabric.cpp
  test_cluster_rotation.cpp
  test_hertz.cpp
  test_collision_measurement.cpp
  test_force_balance.cpp
  test_relaxation_rules.cpp
  test_snapshot.cpp)
target_include_directories(physics_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(physics_tests PRIVATE veridem_core veridem_reference rapidcheck_gtest rapidcheck GTest::gtest_main)
veridem_precompile(physics_tests TESTS)
gtest_discover_tests(physics_tests PROPERTIES LABELS default ENVIRONMENT "RC_PARAMS=seed=20261213 max_success=100"
                     DISCOVERY_TIMEOUT 60)
