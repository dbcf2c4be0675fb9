#include "common/options.h"

#include <cmath>
#include <sstream>

namespace coopnav {
namespace {

std::string FormatNumber(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

std::string FormatRange(double min, double max) {
  return "[" + FormatNumber(min) + ", " + FormatNumber(max) + "]";
}

// "a.goals[3].x_m" -> "a.goals[].x_m": one schema entry for every item of a list of maps.
std::string WithoutListIndices(const std::string& path) {
  std::string out;
  bool in_index = false;
  for (char c : path) {
    if (c == '[') {
      in_index = true;
      out += "[]";
    } else if (c == ']') {
      in_index = false;
    } else if (!in_index) {
      out += c;
    }
  }
  return out;
}

std::string ValueText(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "";
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter out;
  out << YAML::Flow << n;
  return out.c_str();
}

}  // namespace

OptionsReader OptionsReader::FromFile(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ConfigError(path + ": cannot open file");
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ": " + e.what());
  }
  if (!root.IsMap()) throw ConfigError(path + ": top level must be a map of keys");
  auto shared = std::make_shared<Shared>();
  shared->source = path;
  return OptionsReader(root, "", shared);
}

OptionsReader OptionsReader::FromString(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source + ": " + e.what());
  }
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) throw ConfigError(source + ": top level must be a map of keys");
  auto shared = std::make_shared<Shared>();
  shared->source = source;
  return OptionsReader(root, "", shared);
}

OptionsReader::OptionsReader(YAML::Node node, std::string path, std::shared_ptr<Shared> shared)
    : node_(std::move(node)),
      path_(std::move(path)),
      shared_(std::move(shared)),
      consumed_(std::make_shared<std::set<std::string>>()) {
  if (node_.IsMap()) shared_->visited.push_back({path_, node_, consumed_});
}

std::string OptionsReader::KeyPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void OptionsReader::AddError(const std::string& key, const std::string& message) {
  shared_->errors.push_back(KeyPath(key) + ": " + message);
}

bool OptionsReader::Has(const std::string& key) const {
  return node_.IsMap() && node_[key].IsDefined();
}

void OptionsReader::Skip(const std::string& key) { consumed_->insert(key); }

void OptionsReader::SkipAllExcept(const std::string& key) {
  if (!node_.IsMap()) return;
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) continue;  // not a name: Finish() reports it
    const std::string k = kv.first.as<std::string>();
    if (k != key) consumed_->insert(k);
  }
}

YAML::Node OptionsReader::Fetch(const std::string& key) {
  if (!consumed_->insert(key).second) {
    // Reading a key twice is a bug in our code, not in the user's file.
    AddError(key, "read twice (internal error)");
  }
  if (!Has(key)) {
    AddError(key, "missing required key");
    return YAML::Node();
  }
  return node_[key];
}

void OptionsReader::RecordSchema() { shared_->record_schema = true; }

void OptionsReader::Record(const std::string& key, const std::string& type,
                           const std::string& allowed, const YAML::Node& value) {
  if (!shared_->record_schema) return;
  const std::string path = WithoutListIndices(KeyPath(key));
  if (!shared_->schema_paths.insert(path).second) return;
  shared_->schema.push_back({path, type, allowed, ValueText(value)});
}

void OptionsReader::DescribeAllowed(const std::string& key, const std::string& allowed) {
  if (!shared_->record_schema) return;
  const std::string path = WithoutListIndices(KeyPath(key));
  for (auto& e : shared_->schema) {
    if (e.path == path) e.allowed = allowed;
  }
}

double OptionsReader::GetDouble(const std::string& key, double min, double max) {
  YAML::Node n = Fetch(key);
  Record(key, "number", FormatRange(min, max), n);
  if (!n.IsDefined() || n.IsNull()) return min;
  double v = 0.0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v)) {
    AddError(key, "expected a number, got '" + (n.IsScalar() ? n.Scalar() : "a non-scalar") + "'");
    return min;
  }
  if (!std::isfinite(v) || v < min || v > max) {
    AddError(key, FormatNumber(v) + " is outside [" + FormatNumber(min) + ", " + FormatNumber(max) +
                      "]");
    return min;
  }
  return v;
}

int64_t OptionsReader::GetInt(const std::string& key, int64_t min, int64_t max) {
  YAML::Node n = Fetch(key);
  Record(key, "integer", "[" + std::to_string(min) + ", " + std::to_string(max) + "]", n);
  if (!n.IsDefined() || n.IsNull()) return min;
  int64_t v = 0;
  if (!n.IsScalar() || !YAML::convert<int64_t>::decode(n, v)) {
    AddError(key, "expected an integer, got '" + (n.IsScalar() ? n.Scalar() : "a non-scalar") + "'");
    return min;
  }
  if (v < min || v > max) {
    AddError(key, std::to_string(v) + " is outside [" + std::to_string(min) + ", " +
                      std::to_string(max) + "]");
    return min;
  }
  return v;
}

bool OptionsReader::GetBool(const std::string& key) {
  YAML::Node n = Fetch(key);
  Record(key, "boolean", "true | false", n);
  if (!n.IsDefined() || n.IsNull()) return false;
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) {
    AddError(key, "expected true or false, got '" + (n.IsScalar() ? n.Scalar() : "a non-scalar") +
                      "'");
    return false;
  }
  return v;
}

std::string OptionsReader::GetEnumName(const std::string& key,
                                       const std::vector<std::string>& names) {
  std::string allowed;
  for (const auto& name : names) allowed += (allowed.empty() ? "" : " | ") + name;
  Record(key, "enum", allowed, Has(key) ? node_[key] : YAML::Node());
  const bool recording = shared_->record_schema;
  shared_->record_schema = false;  // not a second entry as a plain string
  std::string value = GetString(key);
  shared_->record_schema = recording;
  return value;
}

std::string OptionsReader::GetString(const std::string& key, bool allow_empty) {
  YAML::Node n = Fetch(key);
  Record(key, "string", allow_empty ? "any, may be empty" : "any, not empty", n);
  if (!n.IsDefined()) return "";
  if (n.IsNull()) {
    if (!allow_empty) AddError(key, "must not be empty");
    return "";
  }
  if (!n.IsScalar()) {
    AddError(key, "expected a string");
    return "";
  }
  if (n.Scalar().empty() && !allow_empty) AddError(key, "must not be empty");
  return n.Scalar();
}

std::vector<double> OptionsReader::GetDoubleList(const std::string& key, double min, double max,
                                                 size_t min_size, size_t max_size) {
  YAML::Node n = Fetch(key);
  Record(key, "list of numbers",
         std::to_string(min_size) + " to " + std::to_string(max_size) + " numbers in " +
             FormatRange(min, max),
         n);
  std::vector<double> out;
  if (!n.IsDefined()) return out;
  if (!n.IsSequence()) {
    AddError(key, "expected a list of numbers");
    return out;
  }
  if (n.size() < min_size || n.size() > max_size) {
    AddError(key, "has " + std::to_string(n.size()) + " elements, expected " +
                      std::to_string(min_size) + " to " + std::to_string(max_size));
  }
  for (size_t i = 0; i < n.size(); ++i) {
    double v = 0.0;
    if (!n[i].IsScalar() || !YAML::convert<double>::decode(n[i], v) || !std::isfinite(v)) {
      AddError(key + "[" + std::to_string(i) + "]", "expected a number");
      continue;
    }
    if (v < min || v > max) {
      AddError(key + "[" + std::to_string(i) + "]",
               FormatNumber(v) + " is outside [" + FormatNumber(min) + ", " + FormatNumber(max) +
                   "]");
    }
    out.push_back(v);
  }
  return out;
}

std::vector<std::string> OptionsReader::GetStringList(const std::string& key) {
  YAML::Node n = Fetch(key);
  Record(key, "list of strings", "any", n);
  std::vector<std::string> out;
  if (!n.IsDefined()) return out;
  if (!n.IsSequence()) {
    AddError(key, "expected a list of strings");
    return out;
  }
  for (size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsScalar()) {
      AddError(key + "[" + std::to_string(i) + "]", "expected a string");
      continue;
    }
    out.push_back(n[i].Scalar());
  }
  return out;
}

OptionsReader OptionsReader::Child(const std::string& key) {
  YAML::Node n = Fetch(key);
  if (n.IsDefined() && !n.IsMap()) {
    AddError(key, "expected a map of keys");
    n = YAML::Node();
  }
  return OptionsReader(n.IsDefined() ? n : YAML::Node(YAML::NodeType::Map), KeyPath(key), shared_);
}

std::vector<OptionsReader> OptionsReader::ChildList(const std::string& key) {
  YAML::Node n = Fetch(key);
  Record(key, "list of maps", "any number of items", n);
  std::vector<OptionsReader> out;
  if (!n.IsDefined()) return out;
  if (!n.IsSequence()) {
    AddError(key, "expected a list");
    return out;
  }
  for (size_t i = 0; i < n.size(); ++i) {
    const std::string item_path = KeyPath(key) + "[" + std::to_string(i) + "]";
    if (!n[i].IsMap()) {
      shared_->errors.push_back(item_path + ": expected a map of keys");
      continue;
    }
    out.push_back(OptionsReader(n[i], item_path, shared_));
  }
  return out;
}

void OptionsReader::Finish() {
  for (const auto& v : shared_->visited) {
    for (const auto& kv : v.node) {
      // YAML allows a list or a map as a key ("? [a, b]: 1"); as<std::string> would throw a
      // yaml-cpp exception past every ConfigError handler (found by fuzz/config_fuzzer.cc).
      if (!kv.first.IsScalar()) {
        shared_->errors.push_back((v.path.empty() ? std::string("(top level)") : v.path) +
                                  ": a key that is not a name (a list or a map used as a key)");
        continue;
      }
      const std::string key = kv.first.as<std::string>();
      if (!v.consumed->contains(key)) {
        shared_->errors.push_back((v.path.empty() ? key : v.path + "." + key) +
                                  ": unknown key (misspelled, or not used by this version)");
      }
    }
  }
  if (!shared_->errors.empty()) {
    std::string msg = shared_->source + ": " + std::to_string(shared_->errors.size()) +
                      " configuration error(s):";
    for (const auto& e : shared_->errors) msg += "\n  " + e;
    throw ConfigError(msg);
  }
}

}  // namespace coopnav
