# Compare time of vbi_imgdiff alone (no PNG decoding), 1280x720 by default.
add_executable(bench_regress bench_regress.c)
target_link_libraries(bench_regress PRIVATE vbi)
