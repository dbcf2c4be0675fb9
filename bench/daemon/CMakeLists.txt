add_executable(bench_daemon bench_daemon.cc)
coopnav_common_settings(bench_daemon)
target_link_libraries(bench_daemon PRIVATE coopnav_navigator coopnav_transport benchmark::benchmark)
target_compile_definitions(bench_daemon PRIVATE COOPNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
