# The generated cluster solver under mpirun against the sequential solver. Both cases cut
# their lines into several bundles, so the stored lines (scratch rows) are kept by several
# slaves; the hierarchical case's transmittances read every row, which fetches them back.
find_package(MPI REQUIRED COMPONENTS CXX)
foreach(case
    "cornell_flat;cornell_box;--lines;60000;--lines-per-bundle;8192;--patch-area;0.01;--hierarchy;off"
    "office_hierarchical;office;--lines;30000;--lines-per-bundle;8192;--hierarchy;2")
  list(POP_FRONT case name scene)
  add_test(NAME cluster_matches_sequential_${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cluster_matches_sequential.sh $<TARGET_FILE_DIR:multipath> ${scene} ${case})
  set_tests_properties(cluster_matches_sequential_${name} PROPERTIES TIMEOUT 300)
endforeach()
