# bench_planner: solver benchmarks (and, once the terms are merged, the planning cycle).
add_executable(bench_planner bench_solver.cc)
coopnav_common_settings(bench_planner)
target_link_libraries(bench_planner PRIVATE coopnav_planner_solver benchmark::benchmark)
