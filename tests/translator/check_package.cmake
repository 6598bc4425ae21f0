# Installs this build tree into WORK/prefix and builds package_consumer/ against it
# (find_package(mssp 0.1 CONFIG), mssp_add_program) with Ninja and with Unix Makefiles:
# - with Ninja, runs the translated program in both launch styles; each run must print what
#   the sequential build (SEQUENTIAL) prints;
# - with both, changing a header the program includes translates it again (msspc's
#   dependency file), and a build with nothing changed does not;
# - a request for a version the package is not (0.2) is refused;
# - the installed solver finds its built-in scenes beside itself, after the prefix is moved.
# The program is PROGRAM with one #include of a header of this test's own, to change.
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_TREE} --prefix ${WORK}/prefix
                RESULT_VARIABLE status OUTPUT_QUIET ERROR_VARIABLE errors)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "cmake --install failed:\n${errors}")
endif()
get_filename_component(program_name ${PROGRAM} NAME)
file(READ ${PROGRAM} program_text)
file(WRITE ${WORK}/program/consumer_header.h "// changed by check_package.cmake\n")
file(WRITE ${WORK}/program/${program_name} "#include \"consumer_header.h\"\n${program_text}")

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE errors)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${what} failed:\n${output}\n${errors}")
  endif()
  set(output "${output}" PARENT_SCOPE)
endfunction()

# Configures the consumer into WORK/NAME with GENERATOR, asking for VERSION; sets `output`.
function(configure_consumer name generator version)
  execute_process(COMMAND ${CMAKE_COMMAND} -S ${CONSUMER} -B ${WORK}/${name} -G ${generator}
                          -DCMAKE_PREFIX_PATH=${WORK}/prefix -DMSSP_REQUESTED_VERSION=${version}
                          -DPROGRAM_SOURCE=${WORK}/program/${program_name} -DCMAKE_BUILD_TYPE=Release
                  RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE errors)
  set(output "${output}${errors}" PARENT_SCOPE)
  set(configured ${status} PARENT_SCOPE)
endfunction()

# Builds WORK/NAME after changing the header, then again unchanged: msspc runs the first
# time only.
function(check_header_dependency name)
  file(APPEND ${WORK}/program/consumer_header.h "// again\n")
  run("rebuilding ${name} after a header change" ${CMAKE_COMMAND} --build ${WORK}/${name} -j2)
  if(NOT output MATCHES "msspc: translating")
    message(FATAL_ERROR "${name}: changing an included header did not translate again:\n${output}")
  endif()
  run("rebuilding ${name}" ${CMAKE_COMMAND} --build ${WORK}/${name} -j2)
  if(output MATCHES "msspc: translating")
    message(FATAL_ERROR "${name}: a build with nothing changed translated again:\n${output}")
  endif()
endfunction()

configure_consumer(ninja Ninja 0.1)
if(NOT configured EQUAL 0)
  message(FATAL_ERROR "configuring the consumer project (Ninja) failed:\n${output}")
endif()
run("building the consumer project (Ninja)" ${CMAKE_COMMAND} --build ${WORK}/ninja -j2)
execute_process(COMMAND ${SEQUENTIAL} RESULT_VARIABLE status OUTPUT_VARIABLE expected)
set(mpirun ${MPIEXEC} --allow-run-as-root --oversubscribe)
foreach(launch "-np;3;${WORK}/ninja/mandelbrot"
               "-np;1;${WORK}/ninja/mandelbrot_master;:;-np;2;${WORK}/ninja/mandelbrot_slave")
  execute_process(COMMAND ${mpirun} ${launch} RESULT_VARIABLE status OUTPUT_VARIABLE actual ERROR_VARIABLE errors)
  if(NOT status EQUAL 0 OR NOT actual STREQUAL expected)
    message(FATAL_ERROR "mpirun ${launch} (status ${status}) printed\n${actual}\n${errors}\nexpected\n${expected}")
  endif()
endforeach()
check_header_dependency(ninja)

# The second generator: configured and built only (the runs above are the same code).
configure_consumer(make "Unix Makefiles" 0.1)
if(NOT configured EQUAL 0)
  message(FATAL_ERROR "configuring the consumer project (Unix Makefiles) failed:\n${output}")
endif()
run("building the consumer project (Unix Makefiles)" ${CMAKE_COMMAND} --build ${WORK}/make -j2)
check_header_dependency(make)

configure_consumer(wrong_version Ninja 0.2)
if(configured EQUAL 0 OR NOT output MATCHES "requested version \"0\\.2\".*version: 0\\.1\\.0")
  message(FATAL_ERROR "find_package(mssp 0.2) was not refused as it should be:\n${output}")
endif()

# Built-in scenes: BIN/../share/mssp/scenes, wherever the prefix is. A broken copy of one
# shows which file the solver read.
if(EXISTS ${WORK}/prefix/bin/multipath)
  file(RENAME ${WORK}/prefix ${WORK}/moved)
  set(scene ${WORK}/moved/share/mssp/scenes/cube.obj)
  file(WRITE ${scene} "v not-a-number\n")
  execute_process(COMMAND ${WORK}/moved/bin/multipath --scene cube RESULT_VARIABLE status ERROR_VARIABLE errors)
  if(NOT errors MATCHES "multipath: error: ${scene}:1:")
    message(FATAL_ERROR "the moved solver did not read ${scene} for --scene cube (status ${status}):\n${errors}")
  endif()
endif()
