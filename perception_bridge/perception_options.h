// All of perception_bridge's options, read from the `perception` section of the configuration
// (the perception: section of config/coopnavd.yaml documents every key and its default, which equals the struct
// defaults below and in each component's header).
#pragma once

#include "common/options.h"
#include "perception_bridge/local_obstacles.h"
#include "perception_bridge/obstacle_map.h"
#include "perception_bridge/odometry_history.h"
#include "perception_bridge/prediction.h"
#include "perception_bridge/track_filter.h"

namespace coopnav::perception {

struct PerceptionOptions {
  TrackFilterOptions track_filter;
  OdometryHistoryOptions odometry;
  ObstacleMapOptions obstacle_map;
  LocalObstaclesOptions local_obstacles;
  PredictionOptions prediction;
};

// Reads the `perception` map (pass the reader of that section). Every key is required, range
// checked, and cross-checked; errors are recorded in the reader (the root's Finish() throws).
PerceptionOptions ReadPerceptionOptions(OptionsReader& perception);

}  // namespace coopnav::perception
