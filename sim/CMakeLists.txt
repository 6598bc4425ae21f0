# The simulated cluster solver (optional, when SimGrid's smpicxx and smpirun are installed):
# sim/smpi is a project of its own compiled by smpicxx, built here into build*/smpi, whose
# bin/multipath_cluster_smpi and bin/cg_smpi (from msspc's translation of bench/programs/cg.cpp in
# this build) sim/run-simulated and scripts/scaling-study run under smpirun.
find_program(MSSP_SMPICXX smpicxx)
find_program(MSSP_SMPICC smpicc)
find_program(MSSP_SMPIRUN smpirun)
if(NOT MSSP_SMPICXX OR NOT MSSP_SMPICC OR NOT MSSP_SMPIRUN)
  message(STATUS "sim: SimGrid's smpicxx/smpirun not found: no simulated cluster solver")
  return()
endif()

include(ExternalProject)
set(MSSP_SMPI_BUILD ${CMAKE_BINARY_DIR}/smpi CACHE INTERNAL "the build folder of sim/smpi")
# SMPI_PRETEND_CC=1 only while configuring: smpicxx then links CMake's test programs as a
# plain compiler would; the build itself must run without it.
ExternalProject_Add(multipath_cluster_smpi
  SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/smpi
  BINARY_DIR ${MSSP_SMPI_BUILD}
  CONFIGURE_COMMAND ${CMAKE_COMMAND} -E env SMPI_PRETEND_CC=1
                    ${CMAKE_COMMAND} -S <SOURCE_DIR> -B <BINARY_DIR> -DCMAKE_BUILD_TYPE=Release
                    -DCMAKE_CXX_COMPILER=${MSSP_SMPICXX} -DCMAKE_C_COMPILER=${MSSP_SMPICC}
                    -DMSSP_BENCH_PROGRAMS_DIR=${CMAKE_BINARY_DIR}/bench/programs
  BUILD_COMMAND ${CMAKE_COMMAND} --build <BINARY_DIR> --target multipath_cluster_smpi cg_smpi
  DEPENDS cg_master
  INSTALL_COMMAND ""
  BUILD_ALWAYS ON)
