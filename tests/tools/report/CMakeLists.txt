coopnav_add_test(NAME tools_report_metrics_test SOURCES metrics_test.cc LIBS coopnav_report)
coopnav_add_test(NAME tools_report_render_test SOURCES render_test.cc
                 LIBS coopnav_report PkgConfig::COOPNAV_CAIRO)
coopnav_add_test(NAME tools_report_summary_test SOURCES summary_test.cc LIBS coopnav_report)
foreach(t tools_report_metrics_test tools_report_render_test tools_report_summary_test)
  target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
endforeach()
