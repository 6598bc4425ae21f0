add_executable(radiosity_tests
  closed_scene_test.cpp
  determinism_test.cpp
  effects_test.cpp
  form_factor_test.cpp
  gallery_test.cpp
  hierarchy_test.cpp
  line_hops_test.cpp
  mesh_export_test.cpp
  region_grids_test.cpp
  run_checks_test.cpp
  scene_loading_test.cpp
  stability_test.cpp
  vertex_radiosity_test.cpp
  virtual_walls_test.cpp
)
target_link_libraries(radiosity_tests PRIVATE radiosity_program GTest::gtest_main)
gtest_discover_tests(radiosity_tests TEST_PREFIX radiosity. DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

add_test(NAME radiosity.bad_inputs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs.sh $<TARGET_FILE:multipath>)
add_test(NAME radiosity.output_files COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/output_files.sh $<TARGET_FILE:multipath>)
add_test(NAME radiosity.mesh_outputs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mesh_outputs.sh $<TARGET_FILE:multipath>)
