# LIGGGHTS against the golden set (docs/liggghts.md): the deck translation, the candidate and a
# planted error; the LIGGGHTS parts skip themselves when liggghts is not installed.
# tests/golden/CMakeLists.txt includes every *.cmake here.
add_test(NAME golden_liggghts COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/test_liggghts.py $<TARGET_FILE:veridem>)
set_tests_properties(golden_liggghts PROPERTIES LABELS default TIMEOUT 600)
