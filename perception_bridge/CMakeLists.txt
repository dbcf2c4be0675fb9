# coopnav_perception: human track filter, odometry history, human-free obstacle map from laser
# scans (OctoMap) merged with the static map, local obstacle query (2-D distance field) and human
# prediction. A library with no DDS and no threads: the daemon feeds it common/messages.h values.
add_library(coopnav_perception STATIC
  grid_search.cc
  local_obstacles.cc
  obstacle_map.cc
  odometry_history.cc
  perception_bridge.cc
  perception_options.cc
  prediction.cc
  track_filter.cc
)
coopnav_common_settings(coopnav_perception)
target_include_directories(coopnav_perception PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(coopnav_perception PUBLIC coopnav_common coopnav_deps::octomap
                                                coopnav_deps::dynamicedt3d)
