# The annotated sequential radiosity solver: library `radiosity` (everything the blocks call,
# compiled into master and slave alike once translated) and the `multipath` program.
find_package(embree 3 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

add_library(radiosity STATIC
  command_line.cpp
  embree_scene.cpp
  first_shot.cpp
  global_lines.cpp
  hierarchy/hierarchical_exchange.cpp
  hierarchy/line_hops.cpp
  hierarchy/region_grids.cpp
  hierarchy/subscene_hierarchy.cpp
  hierarchy/subscene_lines.cpp
  hierarchy/transmittance.cpp
  hierarchy/virtual_walls.cpp
  line_casting.cpp
  mesh.cpp
  mesh_export.cpp
  output_files.cpp
  polygon_geometry.cpp
  power_exchange.cpp
  run_resources.cpp
  scene.cpp
  vertex_radiosity.cpp
)
target_include_directories(radiosity PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The built-in scenes: installed, beside the program (bin/../share/mssp/scenes: the top level
# says where from GNUInstallDirs; sim/smpi, which builds this folder alone, does not), else in
# the repository's scenes/.
if(NOT DEFINED MSSP_SCENES_FROM_BINDIR)
  set(MSSP_SCENES_FROM_BINDIR ../share/mssp/scenes)
endif()
get_filename_component(scenes_dir ${CMAKE_CURRENT_SOURCE_DIR}/../scenes ABSOLUTE)
target_compile_definitions(radiosity PRIVATE RADIOSITY_SCENES_DIR="${scenes_dir}"
                                             RADIOSITY_SCENES_FROM_BINDIR="${MSSP_SCENES_FROM_BINDIR}")
target_link_libraries(radiosity PUBLIC embree nlohmann_json::nlohmann_json PkgConfig::STB)

# The annotated program: the state, the program function and its blocks.
add_library(radiosity_program STATIC multipath_program.cpp)
# Blocks report progress through libmssp's progress library (mssp/progress.h), which needs no
# MPI: the master shows a cluster run's reports, the sequential program its own.
target_link_libraries(radiosity_program PUBLIC radiosity mssp::progress)
# The pragmas are for msspc; g++ does not know them.
target_compile_options(radiosity_program PRIVATE -Wno-unknown-pragmas)

add_executable(multipath main.cpp)
target_link_libraries(multipath PRIVATE radiosity_program)
