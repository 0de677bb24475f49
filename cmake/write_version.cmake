# Writes version.cpp (OUTPUT, from INPUT) with the commit the source tree is
# at, run by the build each time (src/CMakeLists.txt).  Taken at configure
# time, the commit would stay that of the last configure, and a run file's
# `generator` attribute would name a commit that did not build it.  A tree
# whose src/, cmake/ or top CMakeLists.txt differ from that commit is marked
# "+modified".  configure_file rewrites the file only when its text changes,
# so a build at an unchanged commit recompiles nothing.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${SOURCE_DIR}
                OUTPUT_VARIABLE VERIDEM_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT VERIDEM_GIT_COMMIT)
  set(VERIDEM_GIT_COMMIT unknown)
else()
  execute_process(COMMAND git status --porcelain --untracked-files=no -- src cmake CMakeLists.txt
                  WORKING_DIRECTORY ${SOURCE_DIR} OUTPUT_VARIABLE changes ERROR_QUIET)
  if(changes)
    string(APPEND VERIDEM_GIT_COMMIT "+modified")
  endif()
endif()
configure_file(${INPUT} ${OUTPUT} @ONLY)
