// Reading coopnavd.yaml as a whole: every component's section, validated together (every key
// consumed once, unknown keys rejected, every value range checked). Shared by coopnavd (start-up
// and SIGHUP), its replay mode, the benchmarks and the tests.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "daemon/navigator_options.h"

namespace coopnav::daemon {

struct LoadedConfig {
  NavigatorOptions options;
  YAML::Node effective;            // the file's tree, as read (for --print-config and diffs)
  std::string robot_profile_text;  // the selected robot profile file's bytes
  std::string dds_profiles_text;   // the Fast DDS XML profiles file's bytes ("" when none)
};

// Throws ConfigError listing every problem, each naming its key. Start-up and reload only.
LoadedConfig LoadConfig(const std::string& path);

}  // namespace coopnav::daemon
