// What the scenario loader and the sweep grid loader share: one message format for every
// problem in a YAML file, "file:line: field: what is wrong (allowed: ...)", each reported once,
// and parsing the text with syntax errors in that same format.
#pragma once

#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <utility>
#include <vector>

#include "aerobull/scenarios/multi_message_error.hpp"

namespace aerobull::scenarios {

/// Collects messages into `errors`; readers of typed fields build on it.
class YamlDiagnostics {
 public:
  YamlDiagnostics(std::string file, std::vector<std::string>& errors)
      : file_(std::move(file)), errors_(errors) {}

  /// One message; `allowed` empty leaves out the "(allowed: ...)" part. A message already
  /// reported is not repeated (a value checked from two places names the same problem).
  void error(int line, const std::string& field, const std::string& what,
             const std::string& allowed) {
    std::string m = file_ + ":" + std::to_string(line) + ": " + field + ": " + what;
    if (!allowed.empty()) m += " (allowed: " + allowed + ")";
    if (seen_.insert(m).second) errors_.push_back(std::move(m));
  }
  void error(const YAML::Node& at, const std::string& field, const std::string& what,
             const std::string& allowed) {
    error(lineOf(at), field, what, allowed);
  }

  /// 1-based line of a node; 0 when the node is not in the file.
  static int lineOf(const YAML::Node& n) { return n.IsDefined() ? n.Mark().line + 1 : 0; }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::vector<std::string>& errors_;
  std::set<std::string> seen_;
};

/// The document in `text`; a syntax error throws ScenarioError naming `file` and the line.
inline YAML::Node parseYamlDocument(const std::string& text, const std::string& file) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError({file + ":" + std::to_string(e.mark.line + 1) + ": (file): " + e.msg +
                         " (allowed: valid YAML)"});
  }
}

}  // namespace aerobull::scenarios
