# Benchmarks of libmssp (not tests): run run_benchmarks.sh; results go to docs/PERFORMANCE.md.
add_executable(bench_block_cost block_cost.cpp)
target_link_libraries(bench_block_cost PRIVATE mssp::mssp)
