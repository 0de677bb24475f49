add_executable(property_tests
  test_precision_agreement.cpp
  test_restitution.cpp
  test_collision_cases.cpp
  test_oblique_collision.cpp
  test_event_scheme.cpp)
target_include_directories(property_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(property_tests PRIVATE veridem_core veridem_reference rapidcheck_gtest rapidcheck GTest::gtest_main)
veridem_precompile(property_tests TESTS)
gtest_discover_tests(property_tests PROPERTIES LABELS default ENVIRONMENT "RC_PARAMS=seed=20261213 max_success=100"
                     DISCOVERY_TIMEOUT 60)
