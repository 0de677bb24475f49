# Hard cases (docs/hard-cases.md): the runtime guards, coincident centres,
# time steps at the stability limit, coordinates far from the origin,
# touching and grazing pairs, extreme polydispersity, long undamped runs.
# Every tolerance is derived in a comment next to its assertion.
add_executable(hard_tests
  test_guards.cpp
  test_time_step_limit.cpp
  test_contact_extremes.cpp
  test_far_from_origin.cpp
  test_polydispersity.cpp
  test_long_undamped_run.cpp
  test_overdamped.cpp
  test_box_strain.cpp
  test_near_jamming.cpp)
target_include_directories(hard_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(hard_tests PRIVATE veridem_core veridem_reference rapidcheck GTest::gtest_main)
veridem_precompile(hard_tests TESTS)
# LongUndampedRun.TenMillionSteps* is the slow version (label slow, below).
gtest_discover_tests(hard_tests PROPERTIES LABELS default TEST_FILTER "-*TenMillionSteps*" DISCOVERY_TIMEOUT 60)
add_test(NAME hard_long_undamped_run_ten_million_steps
         COMMAND hard_tests --gtest_filter=LongUndampedRun.TenMillionSteps*)
set_tests_properties(hard_long_undamped_run_ten_million_steps PROPERTIES LABELS slow TIMEOUT 3600)

# `veridem run` stopped by a guard: the message, the exit code, the dump,
# nothing saved overwritten and no output written.
add_test(NAME hard_guard_cli COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_guard_cli.py $<TARGET_FILE:veridem>)
set_tests_properties(hard_guard_cli PROPERTIES LABELS default)
# Checkpoints: killed and resumed runs end bit-identical (the slow part), and
# refusals of missing, damaged or foreign checkpoints (unittest -k patterns).
add_test(NAME hard_checkpoint_resume COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_checkpoint_cli.py $<TARGET_FILE:veridem>
         -k killed_many_times)
add_test(NAME hard_checkpoint_refusals COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_checkpoint_cli.py $<TARGET_FILE:veridem>
         -k refused)
set_tests_properties(hard_checkpoint_resume hard_checkpoint_refusals PROPERTIES LABELS default)
