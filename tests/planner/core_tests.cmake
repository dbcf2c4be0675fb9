coopnav_add_test(NAME planner_band_test
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/band_test.cc
  LIBS coopnav_planner)
coopnav_add_test(NAME planner_cycle_test
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/cycle_test.cc
  LIBS coopnav_planner)
