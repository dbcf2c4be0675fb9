// Fuzzes the coopnavd configuration readers: the input is a coopnavd.yaml text, read exactly
// as coopnavd's LoadConfig does (daemon sections, perception, global_planner, planner, then
// Finish). Relative paths in it (robot profiles, DDS profiles) resolve against the shipped
// config/ directory, so the seed corpus reaches the robot profile reader too.
//
// Oracle: the only way out of the readers is success or ConfigError; any other exception
// (a yaml-cpp conversion escaping), crash or sanitizer report is a bug, because coopnavd only
// catches ConfigError and would otherwise die with an uncaught exception instead of a message.
#include <cstdint>
#include <string>

#include "common/options.h"
#include "daemon/daemon_options.h"
#include "global/global_planner_options.h"
#include "perception_bridge/perception_options.h"
#include "planner/cooperative_planner.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace coopnav;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    OptionsReader root = OptionsReader::FromString(text, "fuzz.yaml");
    daemon::ReadDaemonOptions(root, COOPNAV_SOURCE_DIR "/config");
    OptionsReader perception = root.Child("perception");
    perception::ReadPerceptionOptions(perception);
    OptionsReader global = root.Child("global_planner");
    global::ReadGlobalPlannerOptions(global);
    OptionsReader planner_section = root.Child("planner");
    planner::ReadPlannerOptions(planner_section);
    root.Finish();
  } catch (const ConfigError&) {
    // The expected outcome for almost every input.
  }
  return 0;
}
