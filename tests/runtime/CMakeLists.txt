# Tests of libmssp: unit tests without MPI, and MPI integration tests that run the walk program
# (hand-written as msspc would emit it) under mpirun.

# The walk program keeps the user's pragmas, which g++ does not know.
foreach(part master slave combined)
  add_executable(walk_${part} walk/walk_${part}.cpp)
  target_link_libraries(walk_${part} PRIVATE mssp::mssp)
  target_compile_options(walk_${part} PRIVATE -Wno-unknown-pragmas)
endforeach()

# Unit tests: predictors, BTB, reorder buffer, version cache, codecs. No MPI run needed.
add_executable(runtime_unit_tests
  unit/block_output_test.cpp
  unit/branch_target_buffer_test.cpp
  unit/broadcast_tree_test.cpp
  unit/cached_test.cpp
  unit/codec_test.cpp
  unit/doorbells_test.cpp
  unit/field_versions_test.cpp
  unit/gathered_body_test.cpp
  unit/instance_sizing_test.cpp
  unit/kept_partials_test.cpp
  unit/piecewise_versions_test.cpp
  unit/reduction_tree_test.cpp
  unit/reorder_buffer_test.cpp
  unit/value_predictor_test.cpp)
target_include_directories(runtime_unit_tests PRIVATE ${MSSP_INTERNAL_INCLUDE})
target_link_libraries(runtime_unit_tests PRIVATE mssp::mssp GTest::gtest_main)
gtest_discover_tests(runtime_unit_tests TEST_PREFIX "runtime_unit.")

# MPI integration tests: the walk program under mpirun (as root, more ranks than cores).
find_package(MPI REQUIRED COMPONENTS CXX)
set(MPIRUN "${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe")
set(MPI_TEST_ENVIRONMENT OMPI_MCA_btl=self,vader,tcp OMPI_MCA_btl_vader_single_copy_mechanism=none)
set(BIN $<TARGET_FILE_DIR:walk_master>)
separate_arguments(MPIRUN_LIST UNIX_COMMAND "${MPIRUN}")

function(add_mpi_test name timeout)
  add_test(NAME ${name} COMMAND ${ARGN})
  set_tests_properties(${name} PROPERTIES TIMEOUT ${timeout} ENVIRONMENT "${MPI_TEST_ENVIRONMENT}")
endfunction()

# Forced mispredictions: still exactly the sequential result, with squashes.
add_mpi_test(runtime_mpi_forced_mispredictions 60
  ${MPIRUN_LIST} -x MSSP_PREDICT=always -np 1 ${BIN}/walk_master --expect-squashes : -np 3 ${BIN}/walk_slave)
# The same with the big reduce's partials kept and merged on the slaves: squashed runs' kept
# partials are dropped, the rest combined in the tree's order.
add_mpi_test(runtime_mpi_forced_mispredictions_merged_on_slaves 60
  ${MPIRUN_LIST} -x MSSP_PREDICT=always -x MSSP_MERGES=slaves -np 1 ${BIN}/walk_master --expect-squashes
  : -np 3 ${BIN}/walk_slave)
# The while loop's exit is predicted taken: the misprediction is recovered.
add_mpi_test(runtime_mpi_loop_exit_recovered 60
  ${MPIRUN_LIST} -np 1 ${BIN}/walk_master --limit 7 --expect-branch-misses : -np 2 ${BIN}/walk_slave)
add_mpi_test(runtime_mpi_same_bits_any_slave_count 180
  ${CMAKE_CURRENT_SOURCE_DIR}/mpi/same_bits_for_any_slave_count.sh "${MPIRUN}" ${BIN})
# The master resets the counter between two runs of the program function: the slaves' copies
# of fields the master changed itself must not be trusted.
add_mpi_test(runtime_mpi_two_runs 60
  ${MPIRUN_LIST} -np 1 ${BIN}/walk_master --runs 2 --limit 9 : -np 2 ${BIN}/walk_slave)
# Slow blocks on the wrongly predicted path past the loop's exit are still running when the
# result is complete: the master collects their results before it returns (else the next
# run receives a stale result, or MPI_Finalize waits forever on a slave's large send).
add_mpi_test(runtime_mpi_ends_after_squashed_runs 60
  ${MPIRUN_LIST} -x MSSP_PREDICT=always -x WALK_SLEEP_US=20000 -np 3 ${BIN}/walk_combined
  --runs 8 --limit 4 --expect-squashes)
add_mpi_test(runtime_mpi_killed_slave 60 ${CMAKE_CURRENT_SOURCE_DIR}/mpi/lost_slave.sh "${MPIRUN}" ${BIN} KILL)
add_mpi_test(runtime_mpi_stopped_slave 60 ${CMAKE_CURRENT_SOURCE_DIR}/mpi/lost_slave.sh "${MPIRUN}" ${BIN} STOP)
# With mpirun keeping the other ranks running, a lost slave costs time, not the run; the last
# slave lost ends the job as before.
add_mpi_test(runtime_mpi_killed_slave_recovered 60
  ${CMAKE_CURRENT_SOURCE_DIR}/mpi/lost_slave.sh "${MPIRUN}" ${BIN} KILL recover)
add_mpi_test(runtime_mpi_stopped_slave_recovered 60
  ${CMAKE_CURRENT_SOURCE_DIR}/mpi/lost_slave.sh "${MPIRUN}" ${BIN} STOP recover)
add_mpi_test(runtime_mpi_last_slave_lost 60
  ${CMAKE_CURRENT_SOURCE_DIR}/mpi/lost_slave.sh "${MPIRUN}" ${BIN} KILL last)
add_mpi_test(runtime_mpi_version_cache_saves_bytes 60
  ${CMAKE_CURRENT_SOURCE_DIR}/mpi/version_cache_saves_bytes.sh "${MPIRUN}" ${BIN})
add_mpi_test(runtime_mpi_trace_and_stats 60 ${CMAKE_CURRENT_SOURCE_DIR}/mpi/trace_and_stats.sh "${MPIRUN}" ${BIN})
# MSSP_STATS and MSSP_TRACE paths that cannot be written: refused before any work; a write that
# fails at the end changes the exit status only.
add_mpi_test(runtime_mpi_stats_and_trace_paths 120
  ${CMAKE_CURRENT_SOURCE_DIR}/mpi/stats_and_trace_paths.sh "${MPIRUN}" ${BIN})
# The whole job stopped for 3 s and continued, with MSSP_SLAVE_TIMEOUT=1: the same output.
add_mpi_test(runtime_mpi_paused_job 120
  env WALK_SLEEP_US=50000 ${CMAKE_CURRENT_SOURCE_DIR}/mpi/paused_job.sh "${MPIRUN}" ${BIN}/walk_master
  ${BIN}/walk_slave --limit 20)
# Blocks of 1.2 s under MSSP_SLAVE_TIMEOUT=0.5: a busy slave's heartbeat comes every quarter of
# the timeout (it came every second, and a timeout of 1 s or less took busy slaves for lost ones).
add_mpi_test(runtime_mpi_long_blocks_short_timeout 60
  env MSSP_SLAVE_TIMEOUT=0.5 WALK_SLEEP_US=1200000 ${MPIRUN_LIST} -np 1 ${BIN}/walk_master --limit 1
  : -np 2 ${BIN}/walk_slave)
# Ranks outnumbering cores: each slave on a core of its own (modulo the cores), unless told
# otherwise or already bound.
add_mpi_test(runtime_mpi_pinned_slaves 120 ${CMAKE_CURRENT_SOURCE_DIR}/mpi/pinned_slaves.sh "${MPIRUN}" ${BIN})
set_tests_properties(runtime_mpi_pinned_slaves PROPERTIES SKIP_RETURN_CODE 77)
# Bad launches: one clear line, non-zero exit.
add_mpi_test(runtime_mpi_no_slaves 30 ${MPIRUN_LIST} -np 1 ${BIN}/walk_master)
set_tests_properties(runtime_mpi_no_slaves PROPERTIES PASS_REGULAR_EXPRESSION "mssp: .walk. has no slaves")
add_mpi_test(runtime_mpi_bad_setting 30
  ${MPIRUN_LIST} -x MSSP_ROB=zero -np 1 ${BIN}/walk_master : -np 1 ${BIN}/walk_slave)
set_tests_properties(runtime_mpi_bad_setting PROPERTIES PASS_REGULAR_EXPRESSION "MSSP_ROB='zero': expected an integer")
# ... and one line for the job, from the master, however many ranks refuse it.
add_mpi_test(runtime_mpi_bad_setting_once 60 ${CMAKE_CURRENT_SOURCE_DIR}/mpi/bad_setting_once.sh "${MPIRUN}" ${BIN})
# A timeout of inf would turn the detection of a frozen slave off without a word.
add_mpi_test(runtime_mpi_infinite_timeout_refused 30
  ${MPIRUN_LIST} -x MSSP_SLAVE_TIMEOUT=inf -np 1 ${BIN}/walk_master : -np 1 ${BIN}/walk_slave)
set_tests_properties(runtime_mpi_infinite_timeout_refused PROPERTIES PASS_REGULAR_EXPRESSION
                     "MSSP_SLAVE_TIMEOUT='inf': expected a finite positive number of seconds")

# A slave that breaks the protocol: each way is one clear error from the master, non-zero exit.
add_executable(rogue_slave mpi/rogue_slave.cpp)
target_include_directories(rogue_slave PRIVATE ${MSSP_INTERNAL_INCLUDE})
target_link_libraries(rogue_slave PRIVATE mssp::mssp)
target_compile_options(rogue_slave PRIVATE -Wno-unknown-pragmas)
foreach(mode_and_message
    "wrong-tables|runs other program tables than the master"
    "truncated-result|bad result from slave rank 1 for block 'advance' .0, 1. at walk_sequential.h:45:1: message truncated"
    "unknown-tag|bad message from rank 1: unexpected message tag 999"
    "foreign-run|bad message from rank 1: result for run [0-9]+, which it was not running")
  string(REPLACE "|" ";" pair "${mode_and_message}")
  list(GET pair 0 mode)
  list(GET pair 1 message)
  add_mpi_test(runtime_mpi_rogue_${mode} 30 ${MPIRUN_LIST} -np 1 ${BIN}/walk_master : -np 1 ${BIN}/rogue_slave ${mode})
  set_tests_properties(runtime_mpi_rogue_${mode} PROPERTIES PASS_REGULAR_EXPRESSION "mssp: [^\n]*${message}")
endforeach()

# The runtime on SimGrid's SMPI, which the simulation study uses: the combined walk program
# built with smpicxx (all of libmssp's sources with it), run by smpirun.
find_program(SMPICXX smpicxx)
find_program(SMPIRUN smpirun)
if(SMPICXX AND SMPIRUN)
  file(GLOB_RECURSE mssp_sources ${PROJECT_SOURCE_DIR}/runtime/src/*.cpp)
  set(walk_smpi ${CMAKE_CURRENT_BINARY_DIR}/smpi/walk_combined)
  add_custom_command(
    OUTPUT ${walk_smpi}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/smpi
    COMMAND ${SMPICXX} -std=c++17 -O1 -w -I${PROJECT_SOURCE_DIR}/runtime/include -I${PROJECT_SOURCE_DIR}/runtime/src
            ${CMAKE_CURRENT_SOURCE_DIR}/walk/walk_combined.cpp ${mssp_sources} -o ${walk_smpi}
    DEPENDS ${mssp_sources} walk/walk_combined.cpp walk/walk_driver.h walk/walk_generated.h walk/walk_sequential.h
    COMMENT "smpicxx: the walk program on simulated MPI"
    VERBATIM)
  add_custom_target(walk_smpi ALL DEPENDS ${walk_smpi})
  add_mpi_test(runtime_smpi_same_bits 300
    ${CMAKE_CURRENT_SOURCE_DIR}/mpi/simulated_same_bits.sh ${SMPIRUN} ${walk_smpi}
    ${CMAKE_CURRENT_SOURCE_DIR}/mpi/cluster_16.xml "${MPIRUN}" ${BIN}/walk_combined)
endif()
