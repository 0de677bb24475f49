# LAMMPS against the golden set (docs/lammps.md): export, serial and mpirun -np 2, the candidate
# and the planted errors; the LAMMPS parts skip themselves when lmp is not installed.
# tests/golden/CMakeLists.txt includes every *.cmake here.
add_test(NAME golden_lammps COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/test_lammps.py $<TARGET_FILE:veridem>)
set_tests_properties(golden_lammps PROPERTIES LABELS default TIMEOUT 600)
