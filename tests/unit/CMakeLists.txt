add_executable(unit_tests
  test_partition.cpp
  test_spatial_sort.cpp
  test_neighbour_list.cpp
  test_wide_screen.cpp
  test_scene_errors.cpp
  test_exact_storage.cpp
  test_registry.cpp
  test_tensor_invariants.cpp
  test_box_deformation.cpp
  test_wrap.cpp
  test_state_reader.cpp
  test_golden_start.cpp
  test_shipped_scenes.cpp
  test_snapshot_fields.cpp
  test_stage_checks.cpp
  test_initial_state.cpp
  test_lammps_export.cpp)
target_include_directories(unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(unit_tests PRIVATE VERIDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(unit_tests PRIVATE veridem_core veridem_reference rapidcheck_gtest rapidcheck GTest::gtest_main)
veridem_precompile(unit_tests TESTS)

gtest_discover_tests(unit_tests PROPERTIES LABELS default ENVIRONMENT "RC_PARAMS=seed=20261213 max_success=100")

# Its own program: test_step_allocations.cpp replaces the global operator new.
add_executable(allocation_tests test_step_allocations.cpp)
target_include_directories(allocation_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(allocation_tests PRIVATE veridem_core GTest::gtest_main)
veridem_precompile(allocation_tests TESTS)
gtest_discover_tests(allocation_tests PROPERTIES LABELS default)
