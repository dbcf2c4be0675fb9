# coopnav_dds_pub / coopnav_dds_sub: a publisher and a subscriber of TrackedHumans and
# LaserScan, as two processes, for the two-process test, the latency check and the demo.
add_library(coopnav_dds_exchange STATIC exchange_payloads.cc)
coopnav_common_settings(coopnav_dds_exchange)
target_link_libraries(coopnav_dds_exchange PUBLIC coopnav_common)

foreach(tool pub sub)
  add_executable(coopnav_dds_${tool} dds_${tool}_main.cc)
  coopnav_common_settings(coopnav_dds_${tool})
  target_link_libraries(coopnav_dds_${tool} PRIVATE coopnav_dds_exchange coopnav_transport
                                                    CLI11::CLI11)
endforeach()
