# bench_planner: solver benchmarks and the planning cycle (ours and Ceres 2.1 on the same terms).
add_executable(bench_planner bench_solver.cc bench_plan_cycle.cc)
coopnav_common_settings(bench_planner)
find_package(Ceres REQUIRED)
target_link_libraries(bench_planner PRIVATE coopnav_planner coopnav_planner_solver Ceres::ceres
  benchmark::benchmark)
