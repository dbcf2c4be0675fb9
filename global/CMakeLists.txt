# coopnav_global: static maps (map_server YAML + PGM), the costmap (inflation, unknown handling,
# human-aware costs around static humans), the OMPL global planner and the replanning policy.
# Library code: no DDS, no threads of its own (the daemon runs it in a worker).
add_library(coopnav_global STATIC
  costmap.cc
  global_planner.cc
  global_planner_options.cc
  human_costs.cc
  map_io.cc
  ompl_log.cc
  path_utils.cc
  replan_policy.cc)
coopnav_common_settings(coopnav_global)
target_include_directories(coopnav_global PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(coopnav_global
  PUBLIC coopnav_common coopnav_deps::ompl
  PRIVATE spdlog::spdlog)
