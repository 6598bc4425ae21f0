# msspc's output for radiosity_src, committed so a reader can see it, built into the cluster
# solver: multipath_master + multipath_slave (mpirun -np 1 multipath_master : -np K
# multipath_slave) and the combined multipath_cluster (mpirun -np K+1; rank 0 is the master).
# The master's main is radiosity_src/main.cpp (every option of the sequential multipath),
# compiled with -Dmain=mssp_user_main: the generated master starts the runtime, then calls it.
set(radiosity_program ${PROJECT_SOURCE_DIR}/radiosity_src/multipath_program.cpp)
set(generated_master ${CMAKE_CURRENT_SOURCE_DIR}/multipath_program_master.cpp)
set(generated_slave ${CMAKE_CURRENT_SOURCE_DIR}/multipath_program_slave.cpp)

add_library(multipath_cluster_cli OBJECT ${PROJECT_SOURCE_DIR}/radiosity_src/main.cpp)
target_compile_definitions(multipath_cluster_cli PRIVATE main=mssp_user_main)
target_link_libraries(multipath_cluster_cli PRIVATE radiosity)

foreach(program multipath_master multipath_slave multipath_cluster)
  if(program STREQUAL "multipath_slave")
    add_executable(${program} ${generated_slave})
  else()
    add_executable(${program} ${generated_master})
    target_link_libraries(${program} PRIVATE multipath_cluster_cli)
  endif()
  target_include_directories(${program} PRIVATE ${PROJECT_SOURCE_DIR}/radiosity_src)
  target_link_libraries(${program} PRIVATE radiosity mssp::mssp)
  target_compile_options(${program} PRIVATE -Wno-unknown-pragmas)
endforeach()
target_compile_definitions(multipath_cluster PRIVATE MSSP_COMBINED)

# `cmake --build build --target regenerate` rewrites the committed files from radiosity_src.
set(translate_command $<TARGET_FILE:msspc> ${radiosity_program} -p ${CMAKE_BINARY_DIR} --root ${PROJECT_SOURCE_DIR})
add_custom_target(regenerate
  COMMAND ${translate_command} -o ${CMAKE_CURRENT_SOURCE_DIR}
  DEPENDS msspc
  COMMENT "msspc: regenerating generated/ from radiosity_src/multipath_program.cpp"
  VERBATIM)

add_test(NAME generated_is_current
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_current.sh ${CMAKE_CURRENT_SOURCE_DIR} ${translate_command})
