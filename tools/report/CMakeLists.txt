# coopnav_report: metrics, pictures and the evaluation summary of simulation runs (no DDS).
if(NOT TARGET PkgConfig::COOPNAV_CAIRO)
  message(FATAL_ERROR "tools/report needs Cairo (Debian: libcairo2-dev)")
endif()
add_library(coopnav_report STATIC metrics.cc render.cc summary.cc)
coopnav_common_settings(coopnav_report)
target_link_libraries(coopnav_report PUBLIC coopnav_common PRIVATE PkgConfig::COOPNAV_CAIRO)
