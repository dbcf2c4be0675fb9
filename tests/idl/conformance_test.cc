// Our IDL must be field for field identical to the ROS 2 .msg definitions (names, order, types,
// nesting), or ROS 2 nodes would decode our samples wrongly. This test parses both.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Field {
  std::string type;  // IDL spelling: "double", "sequence<float>", "geometry_msgs::msg::Pose"
  std::string name;
  std::string array;  // "[36]" for fixed arrays, "" otherwise
  bool operator==(const Field&) const = default;
};

std::ostream& operator<<(std::ostream& os, const Field& f) {
  return os << f.type << " " << f.name << f.array;
}

std::string ReadFile(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

// .msg element type -> IDL type (rosidl's mapping).
std::string IdlType(const std::string& msg_type, const std::string& package) {
  static const std::map<std::string, std::string> kPrimitives = {
      {"bool", "boolean"},  {"byte", "octet"},    {"char", "uint8"},   {"float32", "float"},
      {"float64", "double"}, {"int8", "int8"},    {"uint8", "uint8"},  {"int16", "int16"},
      {"uint16", "uint16"}, {"int32", "int32"},   {"uint32", "uint32"}, {"int64", "int64"},
      {"uint64", "uint64"}, {"string", "string"}};
  if (auto it = kPrimitives.find(msg_type); it != kPrimitives.end()) return it->second;
  const auto slash = msg_type.find('/');
  if (slash == std::string::npos) return package + "::msg::" + msg_type;
  return msg_type.substr(0, slash) + "::msg::" + msg_type.substr(slash + 1);
}

std::vector<Field> ParseMsg(const fs::path& file, const std::string& package) {
  std::vector<Field> fields;
  std::istringstream in(ReadFile(file));
  std::string line;
  while (std::getline(in, line)) {
    line = Trim(line.substr(0, line.find('#')));
    if (line.empty()) continue;
    std::istringstream ls(line);
    std::string type, name;
    ls >> type >> name;
    if (name.find('=') != std::string::npos || line.find('=') != std::string::npos) {
      continue;  // a constant, not a field
    }
    // A trailing default value ("float64 w 1") is allowed by .msg; it is not part of the type.
    Field f;
    f.name = name;
    std::smatch m;
    static const std::regex kArray(R"(^(.*)\[(<=)?(\d*)\]$)");
    if (std::regex_match(type, m, kArray)) {
      const std::string elem = IdlType(m[1], package);
      if (m[3].str().empty()) {
        f.type = "sequence<" + elem + ">";
      } else if (m[2].matched) {
        f.type = "sequence<" + elem + ", " + m[3].str() + ">";
      } else {
        f.type = elem;
        f.array = "[" + m[3].str() + "]";
      }
    } else {
      f.type = IdlType(type, package);
    }
    fields.push_back(f);
  }
  return fields;
}

// Extracts `struct Name { ... };` in `module pkg { module msg { ... } }` from our IDL.
bool ParseIdl(const fs::path& file, const std::string& package, const std::string& name,
              std::vector<Field>* fields, std::string* why) {
  std::string text = ReadFile(file);
  // Drop comments, preprocessor lines and annotations.
  text = std::regex_replace(text, std::regex(R"(//[^\n]*)"), "");
  text = std::regex_replace(text, std::regex(R"(#[^\n]*)"), "");
  text = std::regex_replace(text, std::regex(R"(@\w+\s*(\([^)]*\))?)"), "");
  if (!std::regex_search(text, std::regex("module\\s+" + package + "\\s*\\{\\s*module\\s+msg\\s*\\{"))) {
    *why = "no module " + package + "::msg";
    return false;
  }
  std::smatch m;
  if (!std::regex_search(text, m, std::regex("struct\\s+" + name + "\\s*\\{([^}]*)\\}"))) {
    *why = "no struct " + name;
    return false;
  }
  std::istringstream body(m[1].str());
  std::string decl;
  static const std::regex kField(R"(^(.+?)\s+(\w+)\s*(\[\d+\])?$)");
  while (std::getline(body, decl, ';')) {
    decl = Trim(std::regex_replace(decl, std::regex(R"(\s+)"), " "));
    if (decl.empty()) continue;
    std::smatch fm;
    if (!std::regex_match(decl, fm, kField)) {
      *why = "cannot parse field '" + decl + "'";
      return false;
    }
    std::string type = std::regex_replace(fm[1].str(), std::regex(R"(\s*<\s*)"), "<");
    type = std::regex_replace(type, std::regex(R"(\s*>)"), ">");
    type = std::regex_replace(type, std::regex(R"(\s*,\s*)"), ", ");
    fields->push_back({type, fm[2], fm[3].matched ? fm[3].str() : ""});
  }
  return true;
}

struct MsgFile {
  std::string package;
  std::string name;
  fs::path path;
};

std::vector<MsgFile> FindMsgs(const fs::path& root) {
  std::vector<MsgFile> out;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.path().extension() != ".msg") continue;
    const fs::path msg_dir = e.path().parent_path();
    out.push_back({msg_dir.parent_path().filename().string(), e.path().stem().string(), e.path()});
  }
  return out;
}

void CheckAgainstIdl(const std::vector<MsgFile>& msgs) {
  const fs::path idl_root = fs::path(COOPNAV_SOURCE_DIR) / "idl";
  for (const auto& msg : msgs) {
    SCOPED_TRACE(msg.package + "/msg/" + msg.name);
    const fs::path idl = idl_root / msg.package / "msg" / (msg.name + ".idl");
    ASSERT_TRUE(fs::exists(idl)) << idl << " is missing";
    std::vector<Field> idl_fields;
    std::string why;
    ASSERT_TRUE(ParseIdl(idl, msg.package, msg.name, &idl_fields, &why)) << why;
    EXPECT_EQ(idl_fields, ParseMsg(msg.path, msg.package));
  }
}

TEST(IdlConformance, Ros2StandardTypesMatchTheirMsgDefinitions) {
  const fs::path root = fs::path(COOPNAV_SHARED_DIR) / "ros2_interfaces";
  ASSERT_TRUE(fs::is_directory(root))
      << root
      << " not found: the shared materials sit beside the repository (../shared) or where "
         "COOPNAV_SHARED_DIR says";
  const auto msgs = FindMsgs(root);
  // The issue's list: all of these must be present and checked.
  std::set<std::string> names;
  for (const auto& m : msgs) names.insert(m.package + "/" + m.name);
  for (const char* required :
       {"builtin_interfaces/Time", "builtin_interfaces/Duration", "std_msgs/Header",
        "geometry_msgs/Point", "geometry_msgs/Quaternion", "geometry_msgs/Pose",
        "geometry_msgs/PoseStamped", "geometry_msgs/Pose2D", "geometry_msgs/Vector3",
        "geometry_msgs/Twist", "geometry_msgs/TwistStamped", "geometry_msgs/PoseWithCovariance",
        "geometry_msgs/TwistWithCovariance", "nav_msgs/Odometry", "nav_msgs/Path",
        "nav_msgs/OccupancyGrid", "nav_msgs/MapMetaData", "sensor_msgs/LaserScan"}) {
    EXPECT_TRUE(names.contains(required)) << required;
  }
  CheckAgainstIdl(msgs);
}

TEST(IdlConformance, CoopnavTypesMatchTheirMsgDefinitions) {
  // Our own .msg files let a ROS 2 workspace build an identical coopnav_msgs package.
  const auto msgs = FindMsgs(fs::path(COOPNAV_SOURCE_DIR) / "idl" / "coopnav_msgs");
  EXPECT_GE(msgs.size(), 7u);
  CheckAgainstIdl(msgs);
}

TEST(IdlConformance, ParserCatchesAMismatch) {
  // Guard against a parser that accepts anything: a swapped field order must differ.
  const fs::path tmp = fs::temp_directory_path() / "coopnav_conformance_probe";
  fs::create_directories(tmp / "probe_msgs" / "msg");
  std::ofstream(tmp / "probe_msgs" / "msg" / "P.msg") << "float64 a\nint32 b\n";
  std::ofstream(tmp / "P.idl")
      << "module probe_msgs { module msg { struct P { int32 b; double a; }; }; };\n";
  std::vector<Field> idl;
  std::string why;
  ASSERT_TRUE(ParseIdl(tmp / "P.idl", "probe_msgs", "P", &idl, &why)) << why;
  EXPECT_NE(idl, ParseMsg(tmp / "probe_msgs" / "msg" / "P.msg", "probe_msgs"));
  fs::remove_all(tmp);
}

}  // namespace
