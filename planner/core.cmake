# coopnav_planner: the bands on one shared time grid and the planning cycle (outer loop,
# warm start, command). The cost terms come in through BandTermProvider.
add_library(coopnav_planner STATIC
  ${CMAKE_CURRENT_LIST_DIR}/band.cc
  ${CMAKE_CURRENT_LIST_DIR}/cycle.cc
  ${CMAKE_CURRENT_LIST_DIR}/cycle_options.cc)
coopnav_common_settings(coopnav_planner)
target_include_directories(coopnav_planner PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(coopnav_planner PUBLIC coopnav_planner_solver coopnav_common)
