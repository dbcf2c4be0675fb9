#include "daemon/runtime_parameters.h"

#include <algorithm>

namespace coopnav::daemon {
namespace {

std::string Text(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "(absent)";
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

void DiffNodes(const std::string& prefix, const YAML::Node& a, const YAML::Node& b,
               std::vector<ConfigChange>* out) {
  if (a.IsMap() && b.IsMap()) {
    std::vector<std::string> keys;
    for (const auto& kv : a) keys.push_back(kv.first.Scalar());
    for (const auto& kv : b) {
      if (std::find(keys.begin(), keys.end(), kv.first.Scalar()) == keys.end()) {
        keys.push_back(kv.first.Scalar());
      }
    }
    for (const std::string& k : keys) {
      DiffNodes(prefix.empty() ? k : prefix + "." + k, a[k], b[k], out);
    }
    return;
  }
  const std::string before = Text(a), after = Text(b);
  if (before != after) out->push_back({prefix, before, after, IsDynamicKey(prefix)});
}

}  // namespace

RuntimeParameters RuntimeParametersOf(const NavigatorOptions& options) {
  RuntimeParameters p;
  p.effort = options.planner.effort;
  p.prediction_mode = options.perception.prediction.mode;
  p.freshness = options.daemon.freshness;
  p.max_speed_scale = options.daemon.max_speed_scale;
  p.navigation = options.daemon.navigation;
  p.status_summary_hz = options.daemon.loop.status_summary_hz;
  return p;
}

const std::vector<std::string>& DynamicKeys() {
  static const std::vector<std::string> keys = {
      "planner.effort", "perception.prediction.mode", "safety.*",
      "navigation.*",   "loop.status_summary_hz",
  };
  return keys;
}

bool IsDynamicKey(std::string_view key) {
  for (const std::string& d : DynamicKeys()) {
    if (d.ends_with(".*")) {
      const std::string_view section = std::string_view(d).substr(0, d.size() - 1);  // "safety."
      if (key.starts_with(section) && key.size() > section.size()) return true;
    } else if (key == d) {
      return true;
    }
  }
  return false;
}

std::vector<ConfigChange> DiffConfig(const LoadedConfig& running, const LoadedConfig& next) {
  std::vector<ConfigChange> out;
  DiffNodes("", running.effective, next.effective, &out);
  if (running.robot_profile_text != next.robot_profile_text) {
    out.push_back({"robot profile file", "(contents)", "(changed)", false});
  }
  if (running.dds_profiles_text != next.dds_profiles_text) {
    out.push_back({"DDS profiles file", "(contents)", "(changed)", false});
  }
  return out;
}

ReloadDecision Decide(const std::vector<ConfigChange>& changes) {
  if (changes.empty()) return ReloadDecision::kUnchanged;
  for (const auto& c : changes) {
    if (!c.dynamic) return ReloadDecision::kRestartRequired;
  }
  return ReloadDecision::kApply;
}

std::string Describe(const std::vector<ConfigChange>& changes, bool dynamic) {
  std::string s;
  for (const auto& c : changes) {
    if (c.dynamic != dynamic) continue;
    if (!s.empty()) s += ", ";
    s += c.key + ": " + c.before + " -> " + c.after;
  }
  return s;
}

}  // namespace coopnav::daemon
