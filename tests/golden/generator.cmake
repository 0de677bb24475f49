# The golden set is what the generator makes today, bit for bit, and its
# MANIFEST checksums hold (docs/golden-format.md); the generator refuses
# silent changes; veridem's own scene runner passes its cases.  The four
# quick families are verified by default, moduli and protocol (minutes to
# build) under the label slow, with veridem's command line judged by them.
add_test(NAME golden_verify COMMAND veridem golden verify --dir ${PROJECT_SOURCE_DIR}/golden
                                    --family collisions packings lattices energy)
add_test(NAME golden_generator COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_generator.py $<TARGET_FILE:veridem>
                                       ${PROJECT_SOURCE_DIR})
set_tests_properties(golden_verify golden_generator PROPERTIES LABELS default TIMEOUT 900)
add_test(NAME golden_verify_slow COMMAND veridem golden verify --dir ${PROJECT_SOURCE_DIR}/golden --family moduli protocol)
add_test(NAME golden_slow_families COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_slow_families.py $<TARGET_FILE:veridem>
                                           ${PROJECT_SOURCE_DIR})
set_tests_properties(golden_verify_slow golden_slow_families PROPERTIES LABELS slow TIMEOUT 3600)
