// coopnav_config_doc: writes the parameter reference (docs/parameters.md). It reads the given
// coopnavd.yaml with exactly the readers coopnavd uses, recording the schema, and fails like
// `coopnavd --check-config` if the file is invalid or has a key no reader consumed; then it
// reads every robot profile in the profiles directory the same way.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "common/options.h"
#include "common/robot_profile.h"
#include "daemon/daemon_options.h"
#include "daemon/navigator.h"
#include "global/global_planner_options.h"
#include "perception_bridge/perception_options.h"
#include "planner/cooperative_planner.h"
#include "tools/config_doc/parameter_reference.h"
#include "tools/config_doc/yaml_comments.h"

namespace coopnav::config_doc {
namespace {

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The same sections, in the same order, as coopnavd's LoadConfig (daemon/coopnavd_main.cc).
std::vector<OptionSchemaEntry> ReadDaemonSchema(const std::string& path) {
  OptionsReader root = OptionsReader::FromFile(path);
  root.RecordSchema();
  const std::string dir = std::filesystem::absolute(path).parent_path().string();
  daemon::ReadDaemonOptions(root, dir);
  OptionsReader perception = root.Child("perception");
  perception::ReadPerceptionOptions(perception);
  OptionsReader global = root.Child("global_planner");
  global::ReadGlobalPlannerOptions(global);
  OptionsReader planner_section = root.Child("planner");
  planner::ReadPlannerOptions(planner_section);
  root.Finish();
  return root.schema();
}

RobotProfileSchema ReadProfileSchema(const std::filesystem::path& file) {
  RobotProfileSchema p;
  p.name = file.stem().string();
  OptionsReader r = OptionsReader::FromFile(file.string());
  r.RecordSchema();
  ReadRobotProfile(r);
  r.Finish();
  p.schema = r.schema();
  p.comments = ReadYamlComments(ReadText(file.string()));
  p.description = p.comments[""];
  return p;
}

int Main(int argc, char** argv) {
  CLI::App app{
      "coopnav_config_doc: writes the parameter reference (docs/parameters.md) from the "
      "configuration schema the components record while reading the shipped files."};
  std::string config;
  std::string robots;
  std::string output = "-";
  app.add_option("--config", config, "coopnavd.yaml to read (config/coopnavd.yaml)")->required();
  app.add_option("--robots", robots, "robot profiles directory (config/robots)")->required();
  app.add_option("-o,--output", output, "Markdown file to write; - = stdout");
  CLI11_PARSE(app, argc, argv);

  std::string markdown;
  try {
    const auto daemon_schema = ReadDaemonSchema(config);
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(robots)) {
      if (entry.path().extension() == ".yaml") files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) throw ConfigError(robots + ": no robot profiles (*.yaml)");
    std::vector<RobotProfileSchema> profiles;
    for (const auto& f : files) profiles.push_back(ReadProfileSchema(f));
    markdown =
        RenderParameterReference(daemon_schema, ReadYamlComments(ReadText(config)), profiles);
  } catch (const ConfigError& e) {
    std::cerr << "coopnav_config_doc: " << e.what() << "\n";
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "coopnav_config_doc: " << e.what() << "\n";
    return 2;
  }
  if (output == "-") {
    std::cout << markdown;
  } else {
    std::ofstream out(output);
    out << markdown;
    if (!out) {
      std::cerr << "coopnav_config_doc: cannot write " << output << "\n";
      return 1;
    }
  }
  return 0;
}

}  // namespace
}  // namespace coopnav::config_doc

int main(int argc, char** argv) { return coopnav::config_doc::Main(argc, argv); }
