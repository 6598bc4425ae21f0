# Compiler errors in a translated program name the annotated file and its lines: msspc
# translates INPUT (with its #line directives), then CXX compiles the master and the slave
# with -DMSSP_WRONG_TYPES, which puts type errors into INPUT's blocks and conditions. FileCheck
# matches the diagnostics against INPUT's CHECK lines: BODIES for both programs, CONDITION
# for the master only.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
get_filename_component(stem ${INPUT} NAME_WE)
execute_process(COMMAND ${MSSPC} ${INPUT} -o ${WORK} -- -std=c++17 RESULT_VARIABLE status ERROR_VARIABLE errors)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "msspc failed (${status}):\n${errors}")
endif()
foreach(program master slave)
  execute_process(COMMAND ${CXX} -std=c++17 -fsyntax-only -Wno-unknown-pragmas -DMSSP_WRONG_TYPES
                          -I${RUNTIME_INCLUDE} ${WORK}/${stem}_${program}.cpp
                  RESULT_VARIABLE compiled ERROR_FILE ${WORK}/${program}.errors)
  if(compiled EQUAL 0)
    message(FATAL_ERROR "the ${program} compiled with -DMSSP_WRONG_TYPES")
  endif()
  set(prefixes BODIES)
  if(program STREQUAL "master")
    set(prefixes BODIES,CONDITION)
  endif()
  execute_process(COMMAND ${FILECHECK} --dump-input=fail --check-prefixes=${prefixes} ${INPUT}
                          --input-file ${WORK}/${program}.errors
                  RESULT_VARIABLE check_status)
  if(NOT check_status EQUAL 0)
    message(FATAL_ERROR "the ${program}'s errors do not name the lines of ${INPUT}")
  endif()
endforeach()
