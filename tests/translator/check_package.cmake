# Installs this build tree into WORK/prefix, builds package_consumer/ (find_package(mssp),
# mssp_add_program) against it and runs the translated program in both launch styles; each
# run must print what the sequential build (SEQUENTIAL) prints.
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_TREE} --prefix ${WORK}/prefix
                RESULT_VARIABLE status OUTPUT_QUIET ERROR_VARIABLE errors)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "cmake --install failed:\n${errors}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${CONSUMER} -B ${WORK}/build -DCMAKE_PREFIX_PATH=${WORK}/prefix
                        -DPROGRAM_SOURCE=${PROGRAM} -DCMAKE_BUILD_TYPE=Release
                RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE errors)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "configuring the consumer project failed:\n${output}\n${errors}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK}/build -j2
                RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE errors)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "building the consumer project failed:\n${output}\n${errors}")
endif()
execute_process(COMMAND ${SEQUENTIAL} RESULT_VARIABLE status OUTPUT_VARIABLE expected)
set(mpirun ${MPIEXEC} --allow-run-as-root --oversubscribe)
foreach(launch "-np;3;${WORK}/build/mandelbrot"
               "-np;1;${WORK}/build/mandelbrot_master;:;-np;2;${WORK}/build/mandelbrot_slave")
  execute_process(COMMAND ${mpirun} ${launch} RESULT_VARIABLE status OUTPUT_VARIABLE actual ERROR_VARIABLE errors)
  if(NOT status EQUAL 0 OR NOT actual STREQUAL expected)
    message(FATAL_ERROR "mpirun ${launch} (status ${status}) printed\n${actual}\n${errors}\nexpected\n${expected}")
  endif()
endforeach()
