# The Python golden module (golden/python/veridem_golden.py) on synthetic files, against
# `veridem check` field by field, and on golden/v1 when it holds files (Debian's python3 has h5py
# and numpy). tests/golden/CMakeLists.txt includes every *.cmake here.
add_test(NAME golden_python COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/test_python_module.py $<TARGET_FILE:veridem>)
set_tests_properties(golden_python PROPERTIES LABELS default)
