# The C++ golden reader and checker (golden/cpp, docs/golden-format.md):
# the rule on synthetic files, hostile inputs to `veridem check`, and a
# separate project that finds the installed package.
add_executable(golden_check_tests test_check.cpp)
target_link_libraries(golden_check_tests PRIVATE veridem_golden::veridem_golden veridem_flags GTest::gtest_main)
gtest_discover_tests(golden_check_tests PROPERTIES LABELS default)

# Debian's python3 has h5py and numpy.
add_test(NAME golden_check_cli COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_check_cli.py $<TARGET_FILE:veridem>)
add_test(NAME golden_hostile_inputs COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_hostile_inputs.py
                                            $<TARGET_FILE:veridem>)
set_tests_properties(golden_check_cli golden_hostile_inputs PROPERTIES LABELS default TIMEOUT 300)

# Installs the package into a temporary prefix and builds consumer/ against it.
add_test(NAME golden_consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer -DGENERATOR=${CMAKE_GENERATOR}
                 -DCXX_COMPILER=${CMAKE_CXX_COMPILER} -DC_COMPILER=${CMAKE_C_COMPILER}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.cmake)
set_tests_properties(golden_consumer PROPERTIES LABELS default TIMEOUT 600)

# The other golden tests (golden/python, LAMMPS) register in their own *.cmake here.
file(GLOB registrations CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
list(REMOVE_ITEM registrations ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.cmake)
foreach(registration IN LISTS registrations)
  include(${registration})
endforeach()
