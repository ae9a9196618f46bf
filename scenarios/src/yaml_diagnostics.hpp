// What the scenario, sweep grid and calibration readers share: one message format for every
// problem in a YAML file, "file:line: field: what is wrong (allowed: ...)", each reported once;
// the readers of the fields they have in common (numbers, 3-vectors, seeds, key lists); and
// parsing the text with syntax errors in that same format.
#pragma once

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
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

  /// The number a scalar node holds, unchecked (false: not a scalar, or not a number). The
  /// scenario reader words its own range messages on top of it.
  static bool decodeNumber(const YAML::Node& n, double& v) {
    return n.IsScalar() && YAML::convert<double>::decode(n, v);
  }

  /// A finite number, else "not a finite number (allowed: a number)": the word of the readers
  /// whose fields take any real value (the sweep grid, the calibration).
  std::optional<double> finiteNumber(const YAML::Node& n, const std::string& field) {
    double v = 0.0;
    if (!decodeNumber(n, v) || !std::isfinite(v)) {
      error(n, field, "not a finite number", "a number");
      return std::nullopt;
    }
    return v;
  }

  /// A noise seed, 0 .. 2^64-1.
  std::optional<std::uint64_t> seed(const YAML::Node& n, const std::string& field) {
    std::uint64_t v = 0;
    if (!n.IsScalar() || !YAML::convert<std::uint64_t>::decode(n, v)) {
      error(n, field, "not a non-negative integer", "0 .. 2^64-1");
      return std::nullopt;
    }
    return v;
  }

  /// True when `n` is a list of three entries (the caller reads them, each with its own
  /// range); else reports "must be a list of 3 numbers".
  bool isVector3(const YAML::Node& n, const std::string& field) {
    if (n.IsSequence() && n.size() == 3) return true;
    error(n, field, "must be a list of 3 numbers", "[x, y, z]");
    return false;
  }

  /// Reports every key of `map` that is not in `known` ("unknown key (allowed: a, b, ...)");
  /// the field is path.key, or key at the top level.
  void checkKeys(const YAML::Node& map, const std::string& path,
                 const std::vector<std::string>& known) {
    for (const auto& kv : map) {
      const std::string key = kv.first.as<std::string>();
      if (std::find(known.begin(), known.end(), key) == known.end()) {
        error(kv.first, path.empty() ? key : path + "." + key, "unknown key", joinList(known));
      }
    }
  }

  /// "a, b, c": the lists of allowed names in the messages.
  static std::string joinList(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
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
