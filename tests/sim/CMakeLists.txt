# The simulated cluster solver still gives the sequential result (sim/CMakeLists.txt builds it
# when SimGrid is installed).
if(TARGET multipath_cluster_smpi AND TARGET multipath)
  add_test(NAME sim_matches_sequential
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/simulated_matches_sequential.sh $<TARGET_FILE:multipath>
            ${MSSP_SMPI_BUILD})
  set_tests_properties(sim_matches_sequential PROPERTIES TIMEOUT 300)
endif()
# Conjugate gradients (bench/programs/cg.cpp) on the simulated modern cluster: the sequential
# program's output, the reduced values within 1e-12 and with the same bits for 1 and 4 slaves.
if(TARGET multipath_cluster_smpi AND TARGET cg_sequential)
  add_test(NAME sim_cg_matches_sequential
    COMMAND python3 ${PROJECT_SOURCE_DIR}/examples/check_example.py --mpiexec unused --launch simulated --slaves 1,4
            --ignore-prefix time_seconds: --sequential $<TARGET_FILE:cg_sequential> --combined ${MSSP_SMPI_BUILD}/bin/cg_smpi
            -- 64 40)
  set_tests_properties(sim_cg_matches_sequential PROPERTIES TIMEOUT 120)
endif()
