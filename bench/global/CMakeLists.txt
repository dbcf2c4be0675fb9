# bench_global: BM_PlanOffice (50 x 50 m office at 0.05 m, 20 start/goal pairs, plan time and
# quality against the grid A* oracle of tests/global/), BM_BuildCostmap.
add_executable(bench_global bench_global.cc)
coopnav_common_settings(bench_global)
target_link_libraries(bench_global PRIVATE coopnav_global benchmark::benchmark)
