# The combined cluster solver built for SimGrid's SMPI: a project of its own, configured with
# smpicxx as the C++ compiler (SMPI_PRETEND_CC=1 while configuring, so smpicxx acts as a plain
# compiler for CMake's checks). It reuses the runtime's and the solver's own CMakeLists.txt and
# builds multipath_cluster_smpi: the generated master compiled with -DMSSP_COMBINED (rank 0 is
# the master, the others are slaves), as generated/CMakeLists.txt builds multipath_cluster.
# Given MSSP_BENCH_PROGRAMS_DIR (the main build's bench/programs folder, where msspc wrote the
# ordinary programs' translations), it also builds cg_smpi, conjugate gradients, the same way.
# The runtime sees smpicxx's mpi.h (SMPI_H) and waits with blocking MPI calls, without a
# heartbeat thread (runtime/src/wire/simulated_mpi.h).
cmake_minimum_required(VERSION 3.25)
project(mssp_smpi LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_compile_options(-Wall -Wextra)

get_filename_component(top ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
add_subdirectory(${top}/runtime runtime)
add_subdirectory(${top}/radiosity_src radiosity_src)

add_library(multipath_smpi_cli OBJECT ${top}/radiosity_src/main.cpp)
target_compile_definitions(multipath_smpi_cli PRIVATE main=mssp_user_main)
target_link_libraries(multipath_smpi_cli PRIVATE radiosity)
# The command line is read with CLI11 in command_line.cpp (part of the solver's library).
set_source_files_properties(${top}/radiosity_src/command_line.cpp TARGET_DIRECTORY radiosity PROPERTIES
                            COMPILE_OPTIONS "-include;${CMAKE_CURRENT_SOURCE_DIR}/cli11_under_smpi.h")

add_executable(multipath_cluster_smpi ${top}/generated/multipath_program_master.cpp)
target_compile_definitions(multipath_cluster_smpi PRIVATE MSSP_COMBINED)
target_include_directories(multipath_cluster_smpi PRIVATE ${top}/radiosity_src)
target_link_libraries(multipath_cluster_smpi PRIVATE multipath_smpi_cli radiosity mssp::mssp)
target_compile_options(multipath_cluster_smpi PRIVATE -Wno-unknown-pragmas)

if(MSSP_BENCH_PROGRAMS_DIR)
  add_executable(cg_smpi ${MSSP_BENCH_PROGRAMS_DIR}/cg_msspc/cg_master.cpp)
  target_compile_definitions(cg_smpi PRIVATE MSSP_COMBINED)
  target_link_libraries(cg_smpi PRIVATE mssp::mssp)
  target_compile_options(cg_smpi PRIVATE -Wno-unknown-pragmas)
endif()
