// Pictures of a run in the style of the paper's Fig. 5: the map, the robot's path in red, the
// humans' in blue, time markers every second in the same colour on robot and humans, the
// proposed human trajectories; a second panel with the robot's speed and the closest-human
// distance over time. Cairo, as SVG and PNG.
#pragma once

#include <string>

#include "tools/report/run_log.h"

namespace coopnav::report {

// Writes both files; false with `error` set if either cannot be written.
bool RenderRun(const RunLog& log, const std::string& svg_path, const std::string& png_path,
               std::string* error);

// Where a map point lands in the pictures RenderRun writes for `log` (pixels from the top-left
// corner; the same in both files). For tests and for tools that annotate the picture.
Vec2 MapPointToPixel(const RunLog& log, Vec2 point_in_map);

}  // namespace coopnav::report
