# One golden translation: msspc translates CASE/NAME.cpp; its master, slave, tables header and
# --dump-blocks output (valid JSON) must equal CASE/expected/*, and master (also as the combined
# program) and slave must compile warning-free against the runtime's headers.
# MSSPC_UPDATE_GOLDEN=1 in the environment rewrites the expected files instead.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
execute_process(COMMAND ${MSSPC} ${CASE}/${NAME}.cpp -o ${WORK} --dump-blocks -- -std=c++17 -I${CASE}
                RESULT_VARIABLE status OUTPUT_FILE ${WORK}/${NAME}.blocks.json ERROR_VARIABLE diagnostics)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "msspc failed (${status}):\n${diagnostics}")
endif()
file(READ ${WORK}/${NAME}.blocks.json blocks_json)
string(JSON block_count ERROR_VARIABLE json_error LENGTH "${blocks_json}" blocks)
if(json_error)
  message(FATAL_ERROR "--dump-blocks printed invalid JSON: ${json_error}")
endif()
set(outputs ${NAME}_master.cpp ${NAME}_slave.cpp ${NAME}_tables.h ${NAME}.blocks.json)
if("$ENV{MSSPC_UPDATE_GOLDEN}" STREQUAL "1")
  file(MAKE_DIRECTORY ${CASE}/expected)
  foreach(output ${outputs})
    file(COPY ${WORK}/${output} DESTINATION ${CASE}/expected)
  endforeach()
  message(STATUS "updated ${CASE}/expected")
else()
  foreach(output ${outputs})
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/${output} ${CASE}/expected/${output}
                    RESULT_VARIABLE different)
    if(different)
      execute_process(COMMAND diff -u ${CASE}/expected/${output} ${WORK}/${output})
      message(FATAL_ERROR "${output} differs from ${CASE}/expected/${output} (diff above); if the change "
                          "is intended, run the test with MSSPC_UPDATE_GOLDEN=1")
    endif()
  endforeach()
endif()
foreach(variant master slave combined)
  set(file ${NAME}_${variant}.cpp)
  set(defines "")
  if(variant STREQUAL "combined")
    set(file ${NAME}_master.cpp)
    set(defines -DMSSP_COMBINED)
  endif()
  execute_process(COMMAND ${CXX} -std=c++17 -Wall -Wextra -Wno-unknown-pragmas -Werror -fsyntax-only ${defines}
                          -I${RUNTIME_INCLUDE} -I${CASE} ${WORK}/${file}
                  RESULT_VARIABLE compiled ERROR_VARIABLE compiler_output)
  if(NOT compiled EQUAL 0)
    message(FATAL_ERROR "the generated ${variant} does not compile:\n${compiler_output}")
  endif()
endforeach()
