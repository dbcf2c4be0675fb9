// Reading typed options from YAML so that every key is consumed exactly once, unknown keys are
// rejected and every value is range checked, with errors naming the full key path
// ("planner.weights.safety: 2000 is outside [0, 1000]").
//
// Usage: each component has a plain options struct and a ReadXOptions(OptionsReader&) function.
// Errors are collected rather than thrown one at a time so a user sees every mistake in a file
// at once; the root reader's Finish() throws ConfigError listing all of them. Start-up code only:
// never call this from the planning loop.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <limits>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace coopnav {

class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(const std::string& what) : std::runtime_error(what) {}
};

// One key as a component read it: what the parameter reference (docs/parameters.md, generated
// by tools/config_doc) says about it. Recorded only when the root reader's RecordSchema() was
// called, so the reference is whatever the code checks, never a copy that can drift.
struct OptionSchemaEntry {
  std::string path;     // full dotted path; list items as "a.goals[].x_m"
  std::string type;     // number, integer, boolean, string, enum, list of numbers, ...
  std::string allowed;  // "[0, 232]", "auto | manual", "0 to 64 numbers in [-3, 3]", ...
  std::string value;    // the value in the file that was read, as YAML text
};

class OptionsReader {
 public:
  // Parses a YAML file or text; a syntax error throws ConfigError naming the file and line.
  static OptionsReader FromFile(const std::string& path);
  static OptionsReader FromString(const std::string& text, const std::string& source = "<string>");

  // The full dotted path of this reader's map ("" at the root).
  const std::string& path() const { return path_; }
  bool Has(const std::string& key) const;

  // Required scalars, range checked (inclusive).
  double GetDouble(const std::string& key, double min, double max);
  int64_t GetInt(const std::string& key, int64_t min, int64_t max);
  bool GetBool(const std::string& key);
  std::string GetString(const std::string& key, bool allow_empty = false);
  std::vector<double> GetDoubleList(const std::string& key, double min, double max,
                                    size_t min_size, size_t max_size);
  std::vector<std::string> GetStringList(const std::string& key);

  // One of a fixed set of names mapped to values: GetEnum<Mode>("mode", {{"a", Mode::kA}}).
  template <typename E>
  E GetEnum(const std::string& key, const std::vector<std::pair<std::string, E>>& choices) {
    std::vector<std::string> names;
    for (const auto& choice : choices) names.push_back(choice.first);
    const std::string value = GetEnumName(key, names);
    for (const auto& [name, e] : choices) {
      if (name == value) return e;
    }
    std::string allowed;
    for (const auto& [name, e] : choices) allowed += (allowed.empty() ? "" : ", ") + name;
    AddError(key, "'" + value + "' is not one of {" + allowed + "}");
    return choices.front().second;
  }

  // A nested map. Missing or not a map: an error is recorded and an empty reader returned.
  OptionsReader Child(const std::string& key);
  // A list of maps (e.g. robot footprint points, scenario humans).
  std::vector<OptionsReader> ChildList(const std::string& key);

  // Marks a key as deliberately consumed by someone else (e.g. read by another component).
  void Skip(const std::string& key);
  // Marks every key of this map but `key` as consumed: a component's test reads its own
  // section of the whole coopnavd.yaml.
  void SkipAllExcept(const std::string& key);

  // Records an error about a key of this map (for cross-field checks: "min > max").
  void AddError(const std::string& key, const std::string& message);

  // Root only: reports every key never consumed anywhere in the tree, then throws ConfigError
  // if any error was recorded.
  void Finish();

  // The raw node (for tools that re-emit configuration).
  const YAML::Node& node() const { return node_; }

  // From now on every typed read anywhere in this reader's tree records an OptionSchemaEntry
  // (each path once, in reading order). Values and errors are unaffected.
  void RecordSchema();
  const std::vector<OptionSchemaEntry>& schema() const { return shared_->schema; }
  // Replaces the recorded "allowed" text of a key already read, for checks the typed getter
  // cannot express (a string's syntax). No effect unless recording.
  void DescribeAllowed(const std::string& key, const std::string& allowed);

 private:
  struct Shared {
    std::string source;
    std::vector<std::string> errors;
    // Every map handed out, with the keys consumed from it, checked by Finish().
    struct Visited {
      std::string path;
      YAML::Node node;
      std::shared_ptr<std::set<std::string>> consumed;
    };
    std::vector<Visited> visited;
    bool record_schema = false;
    std::vector<OptionSchemaEntry> schema;
    std::set<std::string> schema_paths;
  };

  OptionsReader(YAML::Node node, std::string path, std::shared_ptr<Shared> shared);
  std::string KeyPath(const std::string& key) const;
  // Fetches a required key, marking it consumed; returns a null node after recording an error.
  YAML::Node Fetch(const std::string& key);
  // GetEnum's non-template part: reads the name and records the key as an enum.
  std::string GetEnumName(const std::string& key, const std::vector<std::string>& names);
  void Record(const std::string& key, const std::string& type, const std::string& allowed,
              const YAML::Node& value);

  YAML::Node node_;
  std::string path_;
  std::shared_ptr<Shared> shared_;
  std::shared_ptr<std::set<std::string>> consumed_;
};

}  // namespace coopnav
