// The comments of a block-style YAML configuration file, by dotted key path. yaml-cpp drops
// comments, and ours carry each parameter's meaning, unit notes and the reasons behind its
// default; the parameter reference (docs/parameters.md) shows them next to the schema.
#pragma once

#include <map>
#include <string>

namespace coopnav::config_doc {

// For every key: the comment lines directly above it (no blank line between) followed by its
// end-of-line comment and that comment's continuation lines (comment-only lines whose '#' is in
// the same column). Comments above the first key are the file's own description, stored under
// the path "". Separator lines ("# ----") are dropped.
// Only what our configuration files use is supported: nested maps, scalars and flow lists.
std::map<std::string, std::string> ReadYamlComments(const std::string& text);

}  // namespace coopnav::config_doc
