#include "tools/config_doc/yaml_comments.h"

#include <sstream>
#include <utility>
#include <vector>

namespace coopnav::config_doc {
namespace {

std::string Trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const size_t e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

void Append(std::string* to, const std::string& text) {
  if (text.empty()) return;
  if (!to->empty()) *to += ' ';
  *to += text;
}

// Position of an end-of-line '#' (preceded by a space, outside quotes), or npos.
size_t CommentStart(const std::string& line, size_t from) {
  char quote = 0;
  for (size_t i = from; i < line.size(); ++i) {
    const char c = line[i];
    if (quote != 0) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#' && i > 0 && (line[i - 1] == ' ' || line[i - 1] == '\t')) {
      return i;
    }
  }
  return std::string::npos;
}

bool IsSeparator(const std::string& text) {
  return text.size() >= 3 && text.find_first_not_of("-=") == std::string::npos;
}

}  // namespace

std::map<std::string, std::string> ReadYamlComments(const std::string& text) {
  std::map<std::string, std::string> comments;
  std::vector<std::pair<size_t, std::string>> parents;  // (indent, key) of enclosing maps
  std::string pending;                                  // comment lines waiting for the next key
  std::string last_path;  // key whose end-of-line comment may continue
  size_t last_column = std::string::npos;
  bool seen_key = false;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (Trim(line).empty()) {
      if (!seen_key && !pending.empty()) {
        Append(&comments[""], pending);
      }
      pending.clear();
      last_path.clear();
      continue;
    }
    const size_t indent = line.find_first_not_of(' ');
    if (line[indent] == '#') {
      const std::string body = Trim(line.substr(indent + 1));
      if (!last_path.empty() && indent == last_column) {
        Append(&comments[last_path], body);
      } else {
        last_path.clear();
        if (!IsSeparator(body)) Append(&pending, body);
      }
      continue;
    }
    const size_t colon = line.find(':', indent);
    if (line[indent] == '-' || colon == std::string::npos) continue;  // list items: not ours
    const std::string key = Trim(line.substr(indent, colon - indent));
    while (!parents.empty() && parents.back().first >= indent) parents.pop_back();
    std::string path;
    for (const auto& p : parents) path += p.second + ".";
    path += key;
    parents.emplace_back(indent, key);

    std::string comment;
    if (seen_key) {
      comment = pending;
    } else {
      Append(&comments[""], pending);  // the file's description, even without a blank line
    }
    seen_key = true;
    pending.clear();
    const size_t hash = CommentStart(line, colon + 1);
    if (hash != std::string::npos) {
      Append(&comment, Trim(line.substr(hash + 1)));
      last_column = hash;
    } else {
      last_column = std::string::npos;
    }
    last_path = path;
    comments[path] = comment;
  }
  return comments;
}

}  // namespace coopnav::config_doc
