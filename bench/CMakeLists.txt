# Google Benchmark micro-benchmarks of the renderer core (not run by ctest; run build/bench/tfs_bench).
add_executable(tfs_bench bench_core.cpp)
target_link_libraries(tfs_bench PRIVATE tfs_renderer tfs_warnings benchmark::benchmark)
