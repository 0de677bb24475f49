# The golden set is what the generator makes today, bit for bit, and its
# MANIFEST checksums hold (docs/golden-format.md); the generator refuses
# silent changes; veridem's own scene runner passes its cases.
add_test(NAME golden_verify COMMAND veridem golden verify --dir ${PROJECT_SOURCE_DIR}/golden)
add_test(NAME golden_generator COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_generator.py $<TARGET_FILE:veridem>
                                       ${PROJECT_SOURCE_DIR})
set_tests_properties(golden_verify golden_generator PROPERTIES LABELS default TIMEOUT 900)
