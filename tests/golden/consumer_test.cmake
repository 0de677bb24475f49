# ctest golden_consumer (cmake -P): install the veridem_golden component of
# BUILD_DIR into a temporary prefix, build consumer/ against it, run it on the
# synthetic fixture (golden_fixture.py) and, when it exists, on
# golden/v1/collisions.h5.
#   -DBUILD_DIR= -DSOURCE_DIR= -DWORK_DIR= -DGENERATOR= -DCXX_COMPILER= -DC_COMPILER=
set(here ${CMAKE_CURRENT_LIST_DIR})
file(REMOVE_RECURSE ${WORK_DIR})

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${ARGN}\n${out}${err}")
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "failed (${status}): ${ARGN}")
  endif()
  set(output "${out}" PARENT_SCOPE)
endfunction()

run(${CMAKE_COMMAND} --install ${BUILD_DIR} --component veridem_golden --prefix ${WORK_DIR}/prefix)
run(/usr/bin/python3 ${here}/golden_fixture.py ${WORK_DIR}/fixture)
run(${CMAKE_COMMAND} -S ${here}/consumer -B ${WORK_DIR}/build -G ${GENERATOR} -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_C_COMPILER=${C_COMPILER})
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)

run(${WORK_DIR}/build/consumer ${WORK_DIR}/fixture/golden/collisions.h5 ${WORK_DIR}/fixture/candidate.h5)
foreach(expected "family collisions, 1 cases" "case collision-head-on: e = 0.80000000000000004" "7 passed, 0 failed, 0 skipped")
  string(FIND "${output}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the consumer's output lacks \"${expected}\"")
  endif()
endforeach()

if(EXISTS ${SOURCE_DIR}/golden/v1/collisions.h5)
  run(${WORK_DIR}/build/consumer ${SOURCE_DIR}/golden/v1/collisions.h5)
endif()
