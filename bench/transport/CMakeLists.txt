add_executable(bench_dds_latency dds_latency_bench.cc)
coopnav_common_settings(bench_dds_latency)
target_link_libraries(bench_dds_latency PRIVATE coopnav_transport coopnav_dds_exchange
                                               benchmark::benchmark)
