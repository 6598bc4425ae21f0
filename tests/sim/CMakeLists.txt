# The simulated cluster solver still gives the sequential result (sim/CMakeLists.txt builds it
# when SimGrid is installed).
if(TARGET multipath_cluster_smpi AND TARGET multipath)
  add_test(NAME sim_matches_sequential
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/simulated_matches_sequential.sh $<TARGET_FILE:multipath>
            ${MSSP_SMPI_BUILD})
  set_tests_properties(sim_matches_sequential PROPERTIES TIMEOUT 300)
endif()
