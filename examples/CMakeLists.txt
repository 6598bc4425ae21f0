# Example programs translated by msspc: each is built as the plain sequential program and,
# through mssp_add_program, as master, slave and combined program. The tests run them
# under mpirun with 1, 2 and 4 slaves in both launch styles and require the output of the
# sequential build (check_example.py: exact, but for values of floating-point reductions,
# which must have the same bits for every slave count and be within 1e-12 of it).
find_package(MPI REQUIRED COMPONENTS CXX)

set(example_arguments_heat 1500)
set(example_arguments_nbody 96 8)
set(example_arguments_mandelbrot 96 48)
set(example_arguments_shares 64 6)
set(example_arguments_rows 40 3)
set(example_arguments_sized 20000 1024)
set(example_arguments_fill 5000 4)
set(example_arguments_stencil 48 12)
set(example_arguments_extremes 30000 4)
set(example_arguments_progress 20000 4)
set(example_arguments_plate 96 120)
set(example_arguments_phases 3000 200)
set(example_arguments_buffers 300 9)
set(example_arguments_life 50 30)

# The n-body example spans files: its state is in a header, its main in main.cpp.
set(example_sources_nbody nbody/main.cpp)

foreach(example heat nbody mandelbrot shares rows sized fill stencil extremes progress plate phases buffers life)
  add_executable(${example}_sequential ${example}/${example}.cpp ${example_sources_${example}})
  target_compile_options(${example}_sequential PRIVATE -Wno-unknown-pragmas)
  if(example_sources_${example})
    mssp_add_program(${example} ${example}/${example}.cpp SOURCES ${example_sources_${example}})
  else()
    mssp_add_program(${example} ${example}/${example}.cpp)
  endif()
  # forced: every speculate() input predicted whatever the confidence (MSSP_PREDICT=always),
  # so mispredictions, squashes and re-issues run through the generated code.
  foreach(launch mpmd combined forced)
    set(test translator_example_${example}_${launch})
    set(environment "OMPI_MCA_btl=self,vader,tcp;OMPI_MCA_btl_vader_single_copy_mechanism=none")
    if(launch STREQUAL "forced")
      set(launch mpmd)
      list(APPEND environment MSSP_PREDICT=always)
    endif()
    add_test(NAME ${test}
             COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_example.py --mpiexec ${MPIEXEC_EXECUTABLE}
                     --launch ${launch} --slaves 1,2,4 --sequential $<TARGET_FILE:${example}_sequential>
                     --master $<TARGET_FILE:${example}_master> --slave $<TARGET_FILE:${example}_slave>
                     --combined $<TARGET_FILE:${example}> -- ${example_arguments_${example}})
    set_tests_properties(${test} PROPERTIES TIMEOUT 300 ENVIRONMENT "${environment}")
  endforeach()
endforeach()

# Rows of a scratch field rebuilt by a second parallel_for: the runtime fetches the kept rows
# back before they are overwritten (a squash could otherwise lose their only copy), and the
# answer is still the sequential one.
add_test(NAME translator_example_rows_rewrite
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_example.py --mpiexec ${MPIEXEC_EXECUTABLE}
                 --launch mpmd --slaves 1,2,4 --sequential $<TARGET_FILE:rows_sequential>
                 --master $<TARGET_FILE:rows_master> --slave $<TARGET_FILE:rows_slave>
                 --combined $<TARGET_FILE:rows> -- 40 3 rewrite)
set_tests_properties(translator_example_rows_rewrite PROPERTIES TIMEOUT 300
                     ENVIRONMENT "OMPI_MCA_btl=self,vader,tcp;OMPI_MCA_btl_vader_single_copy_mechanism=none")

# Loops without chunk(): the runtime sizes their instances by measured cost. However it cuts
# them (by cost, or forced to 1, 7 or 100000 iterations an instance), wherever their rows live
# (kept on the slaves that wrote them, or back on the master), and on any number of slaves, the
# output has the same bits, reductions included (reduction leaves, tree order).
add_test(NAME translator_example_sized_same_bits_any_sizing
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_same_bits.py --mpiexec ${MPIEXEC_EXECUTABLE}
                 --combined $<TARGET_FILE:sized> --slaves 1,2,3 --vary MSSP_INSTANCE_ITERATIONS=unset,1,7,100000
                 --vary MSSP_RESIDENCE=owner,master -- 20000 1024)
set_tests_properties(translator_example_sized_same_bits_any_sizing PROPERTIES TIMEOUT 300
                     ENVIRONMENT "OMPI_MCA_btl=self,vader,tcp;OMPI_MCA_btl_vader_single_copy_mechanism=none")
# The same with the partials kept on the slaves and merged there (the default from 8 slaves on):
# the loop condition reads a sum that is still on its way from them.
add_test(NAME translator_example_sized_same_bits_merged_on_slaves
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_same_bits.py --mpiexec ${MPIEXEC_EXECUTABLE}
                 --combined $<TARGET_FILE:sized> --slaves 1,3 --vary MSSP_INSTANCE_ITERATIONS=unset,1,100000
                 --vary MSSP_MERGES=slaves -- 20000 1024)
set_tests_properties(translator_example_sized_same_bits_merged_on_slaves PROPERTIES TIMEOUT 300
                     ENVIRONMENT "OMPI_MCA_btl=self,vader,tcp;OMPI_MCA_btl_vader_single_copy_mechanism=none")

# Reads a row away (u[k - n] through a helper, r[k - s.n] in the loop) are partitioned reads
# whose halo the master computes at issue; the loop with chunk(500) runs whole chunks per
# instance, each chunk's partial sum added in chunk order. However the loops are cut (runs of
# chunks by cost, one chunk or 7 iterations an instance) and wherever the rows live, the output
# has the same bits.
add_test(NAME translator_example_stencil_same_bits_any_sizing
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_same_bits.py --mpiexec ${MPIEXEC_EXECUTABLE}
                 --combined $<TARGET_FILE:stencil> --slaves 1,2,3 --vary MSSP_INSTANCE_ITERATIONS=unset,1,7
                 --vary MSSP_RESIDENCE=owner,master -- 48 12)
set_tests_properties(translator_example_stencil_same_bits_any_sizing PROPERTIES TIMEOUT 300
                     ENVIRONMENT "OMPI_MCA_btl=self,vader,tcp;OMPI_MCA_btl_vader_single_copy_mechanism=none")

# The whole job (mpirun and every rank) stopped for 3 s, longer than MSSP_SLAVE_TIMEOUT=1, then
# continued, as Ctrl-Z or a batch system's suspend does: no slave is blamed and the output is
# that of an undisturbed run (runtime/README.md, "Faults"). 2000 bodies: a run of about 1.5 s,
# so that the stop falls inside it (96 bodies took 0.7 s, mostly start-up, and a run faster
# than the first had once ended before it could be stopped).
add_test(NAME translator_example_nbody_paused
         COMMAND ${PROJECT_SOURCE_DIR}/tests/runtime/mpi/paused_job.sh
                 "${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe"
                 $<TARGET_FILE:nbody_master> $<TARGET_FILE:nbody_slave> 2000 40)
set_tests_properties(translator_example_nbody_paused PROPERTIES TIMEOUT 120
                     ENVIRONMENT "OMPI_MCA_btl=self,vader,tcp;OMPI_MCA_btl_vader_single_copy_mechanism=none")

# The plate's flat grid t[i * n + j] partitioned by rows: per sweep, far less than a grid moves
# (the rows next to each slave's own), for 2 and 4 slaves (MSSP_STATS).
add_test(NAME translator_example_plate_moves_rows
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/plate/moves_rows.py ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:plate> 96 120)
set_tests_properties(translator_example_plate_moves_rows PROPERTIES TIMEOUT 300
                     ENVIRONMENT "OMPI_MCA_btl=self,vader,tcp;OMPI_MCA_btl_vader_single_copy_mechanism=none")
