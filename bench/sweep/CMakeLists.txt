add_executable(bench_sweep bench_sweep.c)
target_link_libraries(bench_sweep PRIVATE vbi)
