# End-to-end tests of the command (Debian's python3 has h5py and numpy).
add_test(NAME cli COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.py $<TARGET_FILE:veridem>
                          ${PROJECT_SOURCE_DIR}/scenes)
set_tests_properties(cli PROPERTIES LABELS default)

# Every time-series column, the dt path and collide's JSON against independent recomputations.
add_test(NAME reported_quantities COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_reported_quantities.py $<TARGET_FILE:veridem>)
set_tests_properties(reported_quantities PROPERTIES LABELS default)

# veridem reproduce --scale reduced: three samples, the claims, --resume after an interruption.
add_test(NAME reproduce_reduced COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_reproduce.py $<TARGET_FILE:veridem>)
set_tests_properties(reproduce_reduced PROPERTIES LABELS default TIMEOUT 900)

# The full-scale reproduction's record (docs/data/) against docs/reproduction.md and the cross-moduli identity.
add_test(NAME reproduction_record COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_reproduction_record.py)
set_tests_properties(reproduction_record PROPERTIES LABELS default)

# The default scene (the README's main job) against docs/results.md, and its probes against the Hessian route.
add_test(NAME default_scene COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_default_scene.py $<TARGET_FILE:veridem>)
set_tests_properties(default_scene PROPERTIES LABELS default TIMEOUT 900)

# The accuracy-cost frontier's committed CSVs (docs/figures/) against their bounds and docs/accuracy-cost.md.
add_test(NAME frontier_record COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_frontier_record.py)
set_tests_properties(frontier_record PROPERTIES LABELS default)

# docs/tutorial.md's commands, run, against the outputs the page copies.
add_test(NAME tutorial COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_tutorial.py $<TARGET_FILE:veridem>)
set_tests_properties(tutorial PROPERTIES LABELS default)
