# Fault injection for the cluster (inject_faults.py): a translated example (the stencil),
# bench/programs' conjugate gradients, the radiosity cluster solver and the office, each run
# undisturbed and then under faults at seeded points, over shared memory and over TCP. Each
# fault is tried on each program once, on one transport or the other, so that the set stays
# within about a minute; scripts/test-faults tries every fault on every program and transport,
# for as many seeds as it is told.
find_package(MPI REQUIRED COMPONENTS CXX)
if(NOT TARGET stencil_master OR NOT TARGET multipath_master OR NOT TARGET cg_master)
  return()
endif()

foreach(case
    "stencil|shm|kill-slave,stop-slave-long,stop-master-long"
    "stencil|tcp|kill-master,stop-slave-short,pause-job"
    "radiosity|shm|kill-slave,stop-slave-long,pause-job"
    "radiosity|tcp|kill-master,stop-slave-short,stop-master-long"
    # A slave killed at a point drawn in the work: the output is the undisturbed run's, over
    # either transport.
    "cg|shm|kill-slave"
    "cg|tcp|kill-slave"
    "office|shm|kill-slave"
    "office|tcp|kill-slave")
  string(REPLACE "|" ";" case "${case}")
  list(GET case 0 program)
  list(GET case 1 transport)
  list(GET case 2 faults)
  add_test(NAME faults_${program}_${transport}
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/inject_faults.py --mpiexec ${MPIEXEC_EXECUTABLE}
                   --bin $<TARGET_FILE_DIR:stencil_master> --program ${program} --transport ${transport}
                   --faults ${faults} --seed 15)
  set_tests_properties(faults_${program}_${transport} PROPERTIES TIMEOUT 300)
endforeach()
