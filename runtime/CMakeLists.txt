# libmssp: the MPI speculation runtime that msspc's generated programs link.
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(nlohmann_json 3 REQUIRED)

# Progress reports from blocks (mssp/progress.h): a library of its own without MPI, so that
# the sequential build of an annotated program links it too.
add_library(mssp_progress src/progress/progress.cpp)
add_library(mssp::progress ALIAS mssp_progress)
target_include_directories(mssp_progress PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_features(mssp_progress PUBLIC cxx_std_17)
set_target_properties(mssp_progress PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME progress)

add_library(mssp
  src/master/commit.cpp
  src/master/dispatch.cpp
  src/master/engine.cpp
  src/master/head_runs.cpp
  src/master/instance_sizing.cpp
  src/master/broadcast_tree.cpp
  src/master/kept_rows.cpp
  src/master/recovery.cpp
  src/master/reductions.cpp
  src/master/slave_queues.cpp
  src/master/session.cpp
  src/partials/kept_partials.cpp
  src/partials/reduction_tree.cpp
  src/predict/block_predictors.cpp
  src/predict/value_predictor.cpp
  src/process/config.cpp
  src/process/doorbells.cpp
  src/process/idle_waiter.cpp
  src/process/launch.cpp
  src/process/process_world.cpp
  src/process/startup_watch.cpp
  src/report/output_file.cpp
  src/report/stats_file.cpp
  src/report/trace_recorder.cpp
  src/slave/block_output.cpp
  src/slave/slave_loop.cpp
  src/versions/encoded_fields.cpp
  src/versions/field_generation.cpp
  src/versions/field_versions.cpp
  src/versions/piecewise_versions.cpp
  src/wire/gathered_body.cpp
  src/wire/mpi_channel.cpp
  src/wire/simulated_wake.cpp
  src/wire/protocol.cpp
  src/wire/scalar_value.cpp)
add_library(mssp::mssp ALIAS mssp)
target_include_directories(mssp PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(mssp PUBLIC cxx_std_17)
# nlohmann_json is header-only: an installed libmssp.a needs nothing of it.
target_link_libraries(mssp PUBLIC MPI::MPI_CXX mssp_progress PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> Threads::Threads)
find_package(Threads REQUIRED)
set_target_properties(mssp PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Internals the unit tests reach (predictors, BTB, reorder buffer, version cache).
set(MSSP_INTERNAL_INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/src CACHE INTERNAL "libmssp private headers")
