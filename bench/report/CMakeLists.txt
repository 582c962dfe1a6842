# The whole paper report: every study, figure and the animation.
add_executable(bench_report bench_report.c)
target_link_libraries(bench_report PRIVATE vbi)
