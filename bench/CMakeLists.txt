# Google Benchmark micro-benchmarks of the renderer core (not run by ctest; run build/bench/tfs_bench).
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(tfs_bench bench_core.cpp)
  target_link_libraries(tfs_bench PRIVATE tfs_renderer tfs_warnings benchmark::benchmark)
endif()

# The lean GPU benchmark scripts/measure/gpu-bench carries to a lent machine: the core's objects
# it uses and the GL library, with --as-needed so that none of the file-format libraries (which
# only the loaders it does not use need) become its dependencies. `ldd` then lists libepoxy, EGL
# and the C++ runtime.
add_executable(tfs_gpu_bench gpu_bench.cpp ${PROJECT_SOURCE_DIR}/tests/support/cpu_reference.cpp)
target_link_options(tfs_gpu_bench PRIVATE -Wl,--as-needed)
target_link_libraries(tfs_gpu_bench PRIVATE tfs_renderer tfs_warnings CLI11::CLI11)
