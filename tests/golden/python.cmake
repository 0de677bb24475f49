# The Python golden module (golden/python/veridem_golden.py) on synthetic files, and on golden/v1
# when it holds files (Debian's python3 has h5py and numpy).
add_test(NAME golden_python COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/test_python_module.py)
set_tests_properties(golden_python PROPERTIES LABELS default)
