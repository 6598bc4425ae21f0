# msspc's tests: diagnostics (FileCheck on stderr, at [[@LINE]] locations), golden
# translations (expected files, updated with MSSPC_UPDATE_GOLDEN=1) that must compile.
find_program(MSSPC_FILECHECK NAMES FileCheck FileCheck-14 HINTS ${MSSPC_LLVM_TOOLS_DIR} REQUIRED)

file(GLOB diagnostic_inputs ${CMAKE_CURRENT_SOURCE_DIR}/diagnostics/*.cpp)
foreach(input ${diagnostic_inputs})
  get_filename_component(name ${input} NAME_WE)
  add_test(NAME translator_diagnostic_${name}
           COMMAND ${CMAKE_COMMAND} -DMSSPC=$<TARGET_FILE:msspc> -DINPUT=${input}
                   -DFILECHECK=${MSSPC_FILECHECK} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/diagnostics/${name}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_diagnostic.cmake)
  set_tests_properties(translator_diagnostic_${name} PROPERTIES TIMEOUT 60)
endforeach()
# Warnings: the translation goes on, and the warning is printed where the CHECK lines say.
file(GLOB warning_inputs ${CMAKE_CURRENT_SOURCE_DIR}/warnings/*.cpp)
foreach(input ${warning_inputs})
  get_filename_component(name ${input} NAME_WE)
  add_test(NAME translator_warning_${name}
           COMMAND ${CMAKE_COMMAND} -DMSSPC=$<TARGET_FILE:msspc> -DINPUT=${input} -DEXPECT_STATUS=0
                   -DFILECHECK=${MSSPC_FILECHECK} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/warnings/${name}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_diagnostic.cmake)
  set_tests_properties(translator_warning_${name} PROPERTIES TIMEOUT 60)
endforeach()

file(GLOB golden_cases LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/golden/*)
foreach(case ${golden_cases})
  if(NOT IS_DIRECTORY ${case})
    continue()
  endif()
  get_filename_component(name ${case} NAME)
  add_test(NAME translator_golden_${name}
           COMMAND ${CMAKE_COMMAND} -DMSSPC=$<TARGET_FILE:msspc> -DCASE=${case} -DNAME=${name}
                   -DCXX=${CMAKE_CXX_COMPILER} -DRUNTIME_INCLUDE=${PROJECT_SOURCE_DIR}/runtime/include
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/golden/${name}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_golden.cmake)
  set_tests_properties(translator_golden_${name} PROPERTIES TIMEOUT 180)
endforeach()

# Compiler errors in the user's code of a translated program land in the annotated file.
file(GLOB line_directive_inputs ${CMAKE_CURRENT_SOURCE_DIR}/line_directives/*.cpp)
foreach(input ${line_directive_inputs})
  get_filename_component(name ${input} NAME_WE)
  add_test(NAME translator_line_directives_${name}
           COMMAND ${CMAKE_COMMAND} -DMSSPC=$<TARGET_FILE:msspc> -DINPUT=${input} -DCXX=${CMAKE_CXX_COMPILER}
                   -DRUNTIME_INCLUDE=${PROJECT_SOURCE_DIR}/runtime/include -DFILECHECK=${MSSPC_FILECHECK}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/line_directives/${name}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_line_directives.cmake)
  set_tests_properties(translator_line_directives_${name} PROPERTIES TIMEOUT 120)
endforeach()

# --no-line-directives: the same translation without a single #line.
add_test(NAME translator_cli_no_line_directives
         COMMAND sh -c "rm -rf \"$1\" && mkdir -p \"$1\" && \"$0\" \"$2\" -o \"$1\" --no-line-directives -- -std=c++17 && grep -c '^#include' \"$1\"/*_master.cpp && ! grep -l '^#line' \"$1\"/*"
                 $<TARGET_FILE:msspc> ${CMAKE_CURRENT_BINARY_DIR}/no_line_directives
                 ${CMAKE_CURRENT_SOURCE_DIR}/golden/branch_on_computed/branch_on_computed.cpp)

add_test(NAME translator_cli_help COMMAND msspc --help)
set_tests_properties(translator_cli_help PROPERTIES PASS_REGULAR_EXPRESSION "USAGE: msspc \\[options\\] <PROGRAM.cpp>")
# Bad command lines: one clear line each (and a non-zero exit, which the message implies).
add_test(NAME translator_cli_no_output COMMAND msspc ${CMAKE_CURRENT_SOURCE_DIR}/golden/block_basic/block_basic.cpp)
set_tests_properties(translator_cli_no_output PROPERTIES PASS_REGULAR_EXPRESSION "msspc: error: no output folder given")
add_test(NAME translator_cli_missing_program COMMAND msspc ${CMAKE_CURRENT_BINARY_DIR}/no_such_file.cpp -o .)
set_tests_properties(translator_cli_missing_program PROPERTIES PASS_REGULAR_EXPRESSION "msspc: error: cannot read")
add_test(NAME translator_cli_unknown_option COMMAND msspc --output x.cpp)
set_tests_properties(translator_cli_unknown_option PROPERTIES PASS_REGULAR_EXPRESSION "msspc: Unknown command line argument '--output'")
add_test(NAME translator_cli_missing_folder
         COMMAND msspc ${CMAKE_CURRENT_SOURCE_DIR}/golden/block_basic/block_basic.cpp -o ${CMAKE_CURRENT_BINARY_DIR}/no_such_folder -- -std=c++17)
set_tests_properties(translator_cli_missing_folder PROPERTIES PASS_REGULAR_EXPRESSION "output folder .* does not exist")
add_test(NAME translator_cli_dependency_file_without_output
         COMMAND msspc ${CMAKE_CURRENT_SOURCE_DIR}/golden/block_basic/block_basic.cpp --dump-blocks
                 --dependency-file ${CMAKE_CURRENT_BINARY_DIR}/block_basic.d -- -std=c++17)
set_tests_properties(translator_cli_dependency_file_without_output PROPERTIES
                     PASS_REGULAR_EXPRESSION "--dependency-file names what -o writes; give -o OUTDIR too")

# Inputs that are no regular file and outputs that would overwrite an input or each other are
# refused before anything is written; a failed write leaves every output as it was.
add_test(NAME translator_cli_output_paths
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/output_paths.sh $<TARGET_FILE:msspc> ${CMAKE_CURRENT_SOURCE_DIR}/output_paths)
set_tests_properties(translator_cli_output_paths PROPERTIES TIMEOUT 120)

# Inputs that were refused and are valid: their --dump-blocks says what they mean.
add_test(NAME translator_accepted_chunk_digit_separators
         COMMAND msspc ${CMAKE_CURRENT_SOURCE_DIR}/accepted/chunk_digit_separators.cpp --dump-blocks -- -std=c++17)
set_tests_properties(translator_accepted_chunk_digit_separators PROPERTIES PASS_REGULAR_EXPRESSION "\"chunk\": 1000")

# cmake --install and the mssp package, used from a project outside this tree.
if(TARGET mandelbrot_sequential)
  find_package(MPI REQUIRED COMPONENTS CXX)
  add_test(NAME translator_install_package
           COMMAND ${CMAKE_COMMAND} -DBUILD_TREE=${PROJECT_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/package
                   -DCONSUMER=${CMAKE_CURRENT_SOURCE_DIR}/package_consumer
                   -DPROGRAM=${PROJECT_SOURCE_DIR}/examples/mandelbrot/mandelbrot.cpp
                   -DSEQUENTIAL=$<TARGET_FILE:mandelbrot_sequential> -DMPIEXEC=${MPIEXEC_EXECUTABLE}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_package.cmake)
  set_tests_properties(translator_install_package PROPERTIES TIMEOUT 600
                       ENVIRONMENT "OMPI_MCA_btl=self,vader,tcp;OMPI_MCA_btl_vader_single_copy_mechanism=none")
endif()

# -p: the flags come from this build's compile_commands.json (heat_sequential compiles heat.cpp).
if(TARGET heat_sequential)
  add_test(NAME translator_cli_compile_database
           COMMAND msspc ${PROJECT_SOURCE_DIR}/examples/heat/heat.cpp -o ${CMAKE_CURRENT_BINARY_DIR}
                   -p ${PROJECT_BINARY_DIR} --dump-blocks)
  set_tests_properties(translator_cli_compile_database PROPERTIES PASS_REGULAR_EXPRESSION "\"name\": \"sweep\"")
endif()

# Value speculation end to end: the speculate_predictors program (a predictor of each kind)
# translated and run with every speculate() input predicted (MSSP_PREDICT=always); the
# mispredictions must be squashed and recovered, the output must be the sequential one. Its
# blocks are tiny: with MSSP_HEAD_ON_MASTER=off they all go to slaves, where they consume the
# guesses (at the head the master runs them on committed inputs, and on a loaded machine that
# could leave a run with nothing squashed: 1 run in 20 beside another).
if(COMMAND mssp_add_program AND TARGET mssp)
  find_package(MPI REQUIRED COMPONENTS CXX)
  set(walker_source ${CMAKE_CURRENT_SOURCE_DIR}/golden/speculate_predictors/speculate_predictors.cpp)
  add_executable(translator_walker_sequential ${walker_source})
  target_compile_options(translator_walker_sequential PRIVATE -Wno-unknown-pragmas)
  mssp_add_program(translator_walker ${walker_source})
  add_test(NAME translator_speculation_recovered
           COMMAND python3 ${PROJECT_SOURCE_DIR}/examples/check_example.py --mpiexec ${MPIEXEC_EXECUTABLE}
                   --launch mpmd --slaves 1,3 --expect-squashes
                   --sequential $<TARGET_FILE:translator_walker_sequential>
                   --master $<TARGET_FILE:translator_walker_master> --slave $<TARGET_FILE:translator_walker_slave>
                   --combined $<TARGET_FILE:translator_walker>)
  set_tests_properties(translator_speculation_recovered PROPERTIES TIMEOUT 300 ENVIRONMENT
                       "OMPI_MCA_btl=self,vader,tcp;OMPI_MCA_btl_vader_single_copy_mechanism=none;MSSP_PREDICT=always;MSSP_HEAD_ON_MASTER=off")
endif()
