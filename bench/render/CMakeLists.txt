# End-to-end render throughput: simulate, draw, read back, encode, write.
add_executable(bench_render bench_render.c)
target_link_libraries(bench_render PRIVATE vbi)
