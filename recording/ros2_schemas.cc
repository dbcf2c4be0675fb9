#include "recording/ros2_schemas.h"

#include <algorithm>
#include <set>

#include "recording/ros2_msg_texts.h"

namespace coopnav::recording {
namespace {

const std::set<std::string_view> kPrimitives = {"bool",   "byte",  "char",   "float32", "float64",
                                                "int8",   "uint8", "int16",  "uint16",  "int32",
                                                "uint32", "int64", "uint64", "string",  "wstring"};

const std::string_view* FindText(std::string_view type) {
  for (size_t i = 0; i < internal::kMsgTextCount; ++i) {
    if (internal::kMsgTexts[i].name == type) return &internal::kMsgTexts[i].text;
  }
  return nullptr;
}

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

// The non-primitive field types a .msg text refers to, as "pkg/msg/Name", in order of first use.
std::vector<std::string> Dependencies(std::string_view text, std::string_view package) {
  std::vector<std::string> deps;
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    start = end + 1;
    if (const size_t hash = line.find('#'); hash != std::string_view::npos)
      line = line.substr(0, hash);
    line = Trim(line);
    if (line.empty()) continue;
    std::string_view type = line.substr(0, line.find_first_of(" \t"));
    type = type.substr(0, type.find_first_of("[<"));  // arrays and bounded strings
    if (type.empty() || kPrimitives.contains(type)) continue;
    std::string full;
    if (type == "Header") {
      full = "std_msgs/msg/Header";  // the ROS 1 shorthand some definitions still use
    } else if (const size_t slash = type.find('/'); slash == std::string_view::npos) {
      full = std::string(package) + "/msg/" + std::string(type);
    } else if (type.find('/', slash + 1) == std::string_view::npos) {
      full = std::string(type.substr(0, slash)) + "/msg/" + std::string(type.substr(slash + 1));
    } else {
      full = std::string(type);
    }
    if (std::find(deps.begin(), deps.end(), full) == deps.end()) deps.push_back(full);
  }
  return deps;
}

bool Collect(const std::string& type, std::vector<std::string>* order, std::string* error) {
  const std::string_view* text = FindText(type);
  if (text == nullptr) {
    *error = "no message definition embedded for " + type;
    return false;
  }
  const std::string package = type.substr(0, type.find('/'));
  for (const auto& dep : Dependencies(*text, package)) {
    if (std::find(order->begin(), order->end(), dep) != order->end()) continue;
    order->push_back(dep);
    if (!Collect(dep, order, error)) return false;
  }
  return true;
}

}  // namespace

std::string Ros2TypeFromDdsTypeName(std::string_view n) {
  const size_t a = n.find("::msg::dds_::");
  if (a == std::string_view::npos || a == 0 || n.size() < a + 14 || n.back() != '_') return {};
  const std::string_view name = n.substr(a + 13, n.size() - a - 14);
  if (name.empty() || name.find(':') != std::string_view::npos) return {};
  return std::string(n.substr(0, a)) + "/msg/" + std::string(name);
}

std::string DdsTypeNameFromRos2Type(std::string_view t) {
  const size_t a = t.find("/msg/");
  if (a == std::string_view::npos || a == 0 || a + 5 >= t.size()) return {};
  const std::string_view name = t.substr(a + 5);
  if (name.find('/') != std::string_view::npos) return {};
  return std::string(t.substr(0, a)) + "::msg::dds_::" + std::string(name) + "_";
}

bool Ros2MsgDefinition(std::string_view ros2_type, std::string* text, std::string* error) {
  const std::string type(ros2_type);
  std::vector<std::string> deps;
  if (!Collect(type, &deps, error)) return false;
  std::string out(*FindText(type));
  for (const auto& dep : deps) {
    if (!out.empty() && out.back() != '\n') out += '\n';
    out += std::string(80, '=');
    // "MSG: pkg/Name", the spelling of the field types in the .msg texts: readers (Foxglove's
    // @foxglove/rosmsg) match the two literally, and "pkg/msg/Name" fails there.
    out += "\nMSG: " + dep.substr(0, dep.find('/')) + dep.substr(dep.rfind('/')) + "\n";
    out += *FindText(dep);
  }
  *text = std::move(out);
  return true;
}

std::vector<std::string> EmbeddedRos2Types() {
  std::vector<std::string> v;
  for (size_t i = 0; i < internal::kMsgTextCount; ++i) v.emplace_back(internal::kMsgTexts[i].name);
  std::sort(v.begin(), v.end());
  return v;
}

}  // namespace coopnav::recording
