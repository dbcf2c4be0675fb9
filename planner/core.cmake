# coopnav_planner: the bands on one shared time grid and the planning cycle (outer loop,
# warm start, command). The cost terms come in through BandTermProvider; CooperativeTerms is
# the real provider and CooperativePlanner the facade the daemon uses.
add_library(coopnav_planner STATIC
  ${CMAKE_CURRENT_LIST_DIR}/band.cc
  ${CMAKE_CURRENT_LIST_DIR}/cycle.cc
  ${CMAKE_CURRENT_LIST_DIR}/cooperative_terms.cc
  ${CMAKE_CURRENT_LIST_DIR}/cooperative_planner.cc
  ${CMAKE_CURRENT_LIST_DIR}/robot_command.cc)
coopnav_common_settings(coopnav_planner)
target_include_directories(coopnav_planner PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(coopnav_planner PUBLIC coopnav_planner_solver coopnav_planner_terms coopnav_common)
