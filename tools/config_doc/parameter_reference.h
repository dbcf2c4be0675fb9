// Renders the parameter reference (docs/parameters.md) from the schema the components record
// while reading the shipped files (OptionsReader::RecordSchema) and those files' comments.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "common/options.h"

namespace coopnav::config_doc {

struct RobotProfileSchema {
  std::string name;         // file name without .yaml
  std::string description;  // the file's leading comment
  std::vector<OptionSchemaEntry> schema;
  std::map<std::string, std::string> comments;
};

// Markdown: one table per map of coopnavd.yaml (key, type, allowed values, shipped value,
// comment), then one table of the robot profile keys with a column per shipped profile.
std::string RenderParameterReference(const std::vector<OptionSchemaEntry>& daemon_schema,
                                     const std::map<std::string, std::string>& daemon_comments,
                                     const std::vector<RobotProfileSchema>& profiles);

}  // namespace coopnav::config_doc
