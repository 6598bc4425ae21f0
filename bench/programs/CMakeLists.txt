# Ordinary programs written the way a scientist writes them first, annotated with
# #pragma mssp (see README.md): each is built as the plain sequential program (NAME_sequential)
# and through mssp_add_program (NAME_master, NAME_slave, NAME). The tests run each at a small
# size with 1 and 2 slaves and require the sequential build's output (check_example.py), but
# for the line with the program's own compute time. run.sh measures them at full size.
find_package(MPI REQUIRED COMPONENTS CXX)

set(bench_program_test_arguments_cg 40)
set(bench_program_test_arguments_jacobi 48 200)
set(bench_program_test_arguments_kmeans 20000 8)
set(bench_program_test_arguments_sieve 20000000)
set(bench_program_test_arguments_gravity 300 5)
set(bench_program_test_arguments_forest 96 30)
set(bench_program_test_arguments_diffusion 48 40)
set(bench_program_test_arguments_wave 48 70)

foreach(program cg jacobi kmeans sieve gravity forest diffusion wave)
  add_executable(${program}_sequential ${program}.cpp)
  target_compile_options(${program}_sequential PRIVATE -Wno-unknown-pragmas)
  mssp_add_program(${program} ${program}.cpp)
  add_test(NAME bench_programs_${program}
           COMMAND python3 ${PROJECT_SOURCE_DIR}/examples/check_example.py --mpiexec ${MPIEXEC_EXECUTABLE}
                   --launch mpmd --slaves 1,2 --ignore-prefix time_seconds:
                   --sequential $<TARGET_FILE:${program}_sequential>
                   --master $<TARGET_FILE:${program}_master> --slave $<TARGET_FILE:${program}_slave>
                   --combined $<TARGET_FILE:${program}> -- ${bench_program_test_arguments_${program}})
  set_tests_properties(bench_programs_${program} PROPERTIES TIMEOUT 120
                       ENVIRONMENT "OMPI_MCA_btl=self,vader,tcp;OMPI_MCA_btl_vader_single_copy_mechanism=none")
endforeach()

# CG's bytes through the master per iteration stay flat when the grid grows 16 times; the
# halos go from slave to slave. So do the wave's, whose three grids rotate by std::swap (the
# swaps rename the grids where they are), and the forest fire's, whose neighbours wrap around
# a torus (each wrap reads the far side's row).
add_test(NAME bench_programs_cg_master_bytes
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/master_bytes.py ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:cg>)
foreach(program wave forest)
  add_test(NAME bench_programs_${program}_master_bytes
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/master_bytes.py ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:${program}>
                   --steps 10 30)
endforeach()
set_tests_properties(bench_programs_cg_master_bytes bench_programs_wave_master_bytes bench_programs_forest_master_bytes
                     PROPERTIES TIMEOUT 120
                     ENVIRONMENT "OMPI_MCA_btl=self,vader,tcp;OMPI_MCA_btl_vader_single_copy_mechanism=none")

# k-means reduces into vectors (per-cluster sums and counts) in a loop with chunk(): its
# instances are runs of chunks, each chunk's partials added in chunk order. One chunk an
# instance (MSSP_INSTANCE_ITERATIONS=1) and any number of slaves give the same bits.
add_test(NAME bench_programs_kmeans_same_bits_any_sizing
         COMMAND python3 ${PROJECT_SOURCE_DIR}/examples/check_same_bits.py --mpiexec ${MPIEXEC_EXECUTABLE}
                 --combined $<TARGET_FILE:kmeans> --slaves 1,2,3 --vary MSSP_INSTANCE_ITERATIONS=unset,1
                 --ignore-prefix time_seconds: -- 60000 8)
set_tests_properties(bench_programs_kmeans_same_bits_any_sizing PROPERTIES TIMEOUT 300
                     ENVIRONMENT "OMPI_MCA_btl=self,vader,tcp;OMPI_MCA_btl_vader_single_copy_mechanism=none")

# Loops issued ahead: Jacobi's second sweep reads the first's rows (a halo from the neighbour)
# and goes to the slaves before the first has committed; CG's stencil loop likewise after the
# direction update, its loop test checked before the update reaches the head.
add_test(NAME bench_programs_jacobi_loop_ahead
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/loop_ahead.py --mpiexec ${MPIEXEC_EXECUTABLE}
                 --program $<TARGET_FILE:jacobi> --writer forward --reader backward -- 64 200)
add_test(NAME bench_programs_cg_loop_ahead
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/loop_ahead.py --mpiexec ${MPIEXEC_EXECUTABLE}
                 --program $<TARGET_FILE:cg> --writer direction --reader apply -- 64)
set_tests_properties(bench_programs_jacobi_loop_ahead bench_programs_cg_loop_ahead PROPERTIES TIMEOUT 120
                     ENVIRONMENT "OMPI_MCA_btl=self,vader,tcp;OMPI_MCA_btl_vader_single_copy_mechanism=none")
