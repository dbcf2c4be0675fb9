add_executable(bench_daemon bench_daemon.cc)
coopnav_common_settings(bench_daemon)
target_link_libraries(bench_daemon PRIVATE coopnav_navigator coopnav_transport benchmark::benchmark)
target_compile_definitions(bench_daemon PRIVATE COOPNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The real coopnavd process fed over DDS: latency beyond planning and the process's memory.
add_executable(bench_daemon_process bench_daemon_process.cc)
coopnav_common_settings(bench_daemon_process)
target_link_libraries(bench_daemon_process PRIVATE coopnav_transport benchmark::benchmark)
target_compile_definitions(bench_daemon_process PRIVATE COOPNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                        COOPNAV_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
add_dependencies(bench_daemon_process coopnavd)

# Soak: 20 people at 10x input rates against a real coopnavd (docs/reliability.md).
add_executable(bench_soak bench_soak.cc)
coopnav_common_settings(bench_soak)
target_link_libraries(bench_soak PRIVATE coopnav_transport)
target_compile_definitions(bench_soak PRIVATE COOPNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                              COOPNAV_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
add_dependencies(bench_soak coopnavd)
