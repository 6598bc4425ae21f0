# Tests of libmssp: unit tests without MPI, and MPI integration tests that run the walk program
# (hand-written as msspc would emit it) under mpirun.

# The walk program keeps the user's pragmas, which g++ does not know.
foreach(part master slave combined)
  add_executable(walk_${part} walk/walk_${part}.cpp)
  target_link_libraries(walk_${part} PRIVATE mssp::mssp)
  target_compile_options(walk_${part} PRIVATE -Wno-unknown-pragmas)
endforeach()
