# libmssp: the MPI speculation runtime that msspc's generated programs link.
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(nlohmann_json 3 REQUIRED)

add_library(mssp
  src/config.cpp
  src/field_generation.cpp
  src/field_versions.cpp
  src/gathered_body.cpp
  src/idle_waiter.cpp
  src/instance_sizing.cpp
  src/kept_partials.cpp
  src/launch.cpp
  src/block_output.cpp
  src/master_commit.cpp
  src/master_dispatch.cpp
  src/master_engine.cpp
  src/master_head_runs.cpp
  src/master_partials.cpp
  src/master_kept_rows.cpp
  src/master_session.cpp
  src/mpi_channel.cpp
  src/piecewise_versions.cpp
  src/process_world.cpp
  src/protocol.cpp
  src/reduction_tree.cpp
  src/scalar_value.cpp
  src/slave_loop.cpp
  src/output_file.cpp
  src/stats_file.cpp
  src/trace_recorder.cpp
  src/value_predictor.cpp)
add_library(mssp::mssp ALIAS mssp)
target_include_directories(mssp PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(mssp PUBLIC cxx_std_17)
# nlohmann_json is header-only: an installed libmssp.a needs nothing of it.
target_link_libraries(mssp PUBLIC MPI::MPI_CXX PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> Threads::Threads)
find_package(Threads REQUIRED)
set_target_properties(mssp PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Internals the unit tests reach (predictors, BTB, reorder buffer, version cache).
set(MSSP_INTERNAL_INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/src CACHE INTERNAL "libmssp private headers")
