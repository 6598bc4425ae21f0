# libFuzzer targets (clang only): the OBJ + MTL reader, the multipath command line, the
# runtime's message decoding and msspc's pragma front end, each built from the few sources it fuzzes. Each runs as the test
# fuzz_NAME for a bounded number of runs from its seed corpus (corpus/NAME/), with its
# dictionary NAME.dict if there is one. Two ways in:
#   - the whole project with -DMSSP_FUZZ=ON (and clang as the compiler);
#   - this folder alone, `cmake -S tests/fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++-14`,
#     which configures in a few seconds (no MPI or Embree to find): scripts/test-fuzz.
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.25)
  project(mssp_fuzz LANGUAGES C CXX)  # C: LLVM's FindFFI needs it
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  add_compile_options(-Wall -Wextra)
  enable_testing()
  set(MSSP_FUZZ ON)
  get_filename_component(root ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
else()
  option(MSSP_FUZZ "Build the libFuzzer targets (clang only) and run each briefly as a test" OFF)
  set(root ${PROJECT_SOURCE_DIR})
endif()
if(NOT MSSP_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-14 "
                      "(scripts/test-fuzz does)")
endif()

set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
set(MSSP_FUZZ_RUNS 20000 CACHE STRING "runs of each fuzz target in its test (-1: no limit)")
set(MSSP_FUZZ_SECONDS 15 CACHE STRING "at most this long for each fuzz target in its test")
set(radiosity ${root}/radiosity_src)

# add_fuzzer(NAME [RUNS N] SOURCES...): NAME_fuzzer and the test fuzz_NAME, which runs it
# MSSP_FUZZ_RUNS times, or N when fewer (a slow target), unless MSSP_FUZZ_RUNS is -1.
function(add_fuzzer name)
  cmake_parse_arguments(PARSE_ARGV 1 fuzzer "" "RUNS" "")
  set(runs ${MSSP_FUZZ_RUNS})
  if(fuzzer_RUNS AND NOT runs EQUAL -1 AND fuzzer_RUNS LESS runs)
    set(runs ${fuzzer_RUNS})
  endif()
  add_executable(${name}_fuzzer ${fuzzer_UNPARSED_ARGUMENTS})
  target_compile_options(${name}_fuzzer PRIVATE ${fuzz_flags} -g -O1)
  target_link_options(${name}_fuzzer PRIVATE ${fuzz_flags})
  set(dictionary)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict)
    set(dictionary -dict=${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict)
  endif()
  # The seeds are copied, so that what the run adds to its corpus stays in the build tree.
  add_test(NAME fuzz_${name}
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0:abort_on_error=1
            ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh $<TARGET_FILE:${name}_fuzzer>
            ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${CMAKE_CURRENT_BINARY_DIR}/corpus_${name}
            -runs=${runs} -max_total_time=${MSSP_FUZZ_SECONDS} ${dictionary})
  set_tests_properties(fuzz_${name} PROPERTIES TIMEOUT 900)
endfunction()

# The scene reader and what it calls; where the built-in scenes are does not matter here.
set(scene_sources ${radiosity}/scene.cpp ${radiosity}/polygon_geometry.cpp)
set(scene_definitions RADIOSITY_SCENES_DIR="${root}/scenes" RADIOSITY_SCENES_FROM_BINDIR="../share/mssp/scenes")

add_fuzzer(scene scene_fuzzer.cpp ${scene_sources})
add_fuzzer(command_line command_line_fuzzer.cpp ${radiosity}/command_line.cpp ${scene_sources})
foreach(target scene_fuzzer command_line_fuzzer)
  target_include_directories(${target} PRIVATE ${radiosity})
  target_compile_definitions(${target} PRIVATE ${scene_definitions})
endforeach()

add_fuzzer(messages messages_fuzzer.cpp ${root}/runtime/src/wire/protocol.cpp)
target_include_directories(messages_fuzzer PRIVATE ${root}/runtime/include ${root}/runtime/src)

# The pragma parser on Clang's preprocessor: its own source instrumented, Clang's libraries
# as they are (built without exceptions, like msspc_lib). A run preprocesses a file, about
# 1 ms: 5000 runs in CI.
include(${root}/translator/cmake/ClangLibraries.cmake)
add_fuzzer(pragma RUNS 5000 pragma_fuzzer.cpp ${root}/translator/lib/PragmaHandler.cpp)
target_include_directories(pragma_fuzzer PRIVATE ${root}/translator/lib ${root}/translator/include ${root}/runtime/include)
target_include_directories(pragma_fuzzer SYSTEM PRIVATE ${LLVM_INCLUDE_DIRS} ${CLANG_INCLUDE_DIRS})
target_compile_options(pragma_fuzzer PRIVATE -fno-exceptions)
target_link_libraries(pragma_fuzzer PRIVATE clang-cpp LLVM)
