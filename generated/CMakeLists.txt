# msspc's output for radiosity_src, committed so a reader can see it, built into the cluster
# solver: multipath_master + multipath_slave (mpirun -np 1 multipath_master : -np K
# multipath_slave) and the combined multipath_cluster (mpirun -np K+1; rank 0 is the master).
# The master's main is radiosity_src/main.cpp (every option of the sequential multipath),
# compiled with -Dmain=mssp_user_main: the generated master starts the runtime, then calls it.
set(radiosity_program ${PROJECT_SOURCE_DIR}/radiosity_src/multipath_program.cpp)
mssp_add_program(multipath ${radiosity_program}
                 TRANSLATED ${CMAKE_CURRENT_SOURCE_DIR}
                 COMBINED multipath_cluster
                 MASTER_SOURCES ${PROJECT_SOURCE_DIR}/radiosity_src/main.cpp
                 LINK_LIBRARIES radiosity)

# `cmake --build build --target regenerate` rewrites the committed files from radiosity_src.
set(translate_command $<TARGET_FILE:msspc> ${radiosity_program} -p ${CMAKE_BINARY_DIR} --root ${PROJECT_SOURCE_DIR})
add_custom_target(regenerate
  COMMAND ${translate_command} -o ${CMAKE_CURRENT_SOURCE_DIR}
  DEPENDS msspc
  COMMENT "msspc: regenerating generated/ from radiosity_src/multipath_program.cpp"
  VERBATIM)

add_test(NAME generated_is_current
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_current.sh ${CMAKE_CURRENT_SOURCE_DIR} ${translate_command})
