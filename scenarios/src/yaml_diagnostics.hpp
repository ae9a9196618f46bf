// What the scenario, sweep grid and calibration readers share: one message format for every
// problem in a YAML file, "file:line: field: what is wrong (allowed: ...)", each reported once;
// the readers of the fields they have in common (numbers, 3-vectors, seeds, key lists); and
// parsing the text with syntax errors in that same format; reading a file within the size, nesting
// and node limits below (each broken limit is one line naming the file and the allowed range).
#pragma once

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "aerobull/scenarios/multi_message_error.hpp"

namespace aerobull::scenarios {

// Limits of every YAML file the scenario, grid and calibration readers take (README, "Input
// limits"). Shipped files are far inside them (scenarios < 4 KB, nesting 4, < 200 nodes); a
// file beyond one is a mistake or hostile, refused before its content is read any further.
inline constexpr std::uintmax_t kMaxYamlFileBytes = 1u << 20;  // 1 MiB
/// Levels of lists and mappings (a scenario's phases[i].waypoint_m is 4).
inline constexpr int kMaxYamlNestingDepth = 16;
/// Nodes counted with every alias expanded: an alias of an alias ("billion laughs") is refused
/// instead of being expanded by the grid's YAML emitter.
inline constexpr std::size_t kMaxYamlNodes = 100000;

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
      const std::string key = keyText(kv.first);
      if (std::find(known.begin(), known.end(), key) == known.end()) {
        error(kv.first, path.empty() ? key : path + "." + key, "unknown key", joinList(known));
      }
    }
  }

  /// A mapping key as text. YAML allows lists, mappings and null as keys, which no reader
  /// knows: they read as "(non-string)", an unknown key, instead of a conversion exception.
  static std::string keyText(const YAML::Node& key) {
    return key.IsScalar() ? key.Scalar() : "(non-string)";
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

/// Throws ScenarioError when `root` nests lists and mappings deeper than kMaxYamlNestingDepth or
/// holds more than kMaxYamlNodes nodes (aliases expanded). Walks with its own stack: a deep
/// document cannot overflow the call stack here.
inline void checkYamlShape(const YAML::Node& root, const std::string& file) {
  struct Item {
    YAML::Node node;
    int depth;  // lists and mappings from the root down to this node, itself included
  };
  std::vector<Item> stack{{root, root.IsMap() || root.IsSequence() ? 1 : 0}};
  std::size_t nodes = 0;
  while (!stack.empty()) {
    const Item item = stack.back();
    stack.pop_back();
    if (++nodes > kMaxYamlNodes) {
      throw ScenarioError({file + ":" + std::to_string(YamlDiagnostics::lineOf(item.node)) +
                           ": (file): more than " + std::to_string(kMaxYamlNodes) +
                           " values, aliases expanded (allowed: at most " +
                           std::to_string(kMaxYamlNodes) + ")"});
    }
    if (item.depth > kMaxYamlNestingDepth) {
      throw ScenarioError({file + ":" + std::to_string(YamlDiagnostics::lineOf(item.node)) +
                           ": (file): lists and mappings nested " + std::to_string(item.depth) +
                           " deep (allowed: at most " + std::to_string(kMaxYamlNestingDepth) +
                           " levels)"});
    }
    auto push = [&](const YAML::Node& child) {
      stack.push_back({child, item.depth + (child.IsMap() || child.IsSequence() ? 1 : 0)});
    };
    if (item.node.IsSequence()) {
      for (const YAML::Node& child : item.node) push(child);
    } else if (item.node.IsMap()) {
      for (const auto& kv : item.node) {
        push(kv.first);
        push(kv.second);
      }
    }
  }
}

/// The document in `text`; a syntax error, a text over kMaxYamlFileBytes or a document beyond
/// checkYamlShape's limits throws ScenarioError naming `file` and the line.
inline YAML::Node parseYamlDocument(const std::string& text, const std::string& file) {
  if (text.size() > kMaxYamlFileBytes) {
    throw ScenarioError({file + ":0: (file): " + std::to_string(text.size()) +
                         " bytes (allowed: at most " + std::to_string(kMaxYamlFileBytes) +
                         " bytes)"});
  }
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError({file + ":" + std::to_string(e.mark.line + 1) + ": (file): " + e.msg +
                         " (allowed: valid YAML)"});
  }
  checkYamlShape(root, file);
  return root;
}

/// The text of the `what` file ("scenario", "grid") at `path`. A folder, a device or a file
/// over kMaxYamlFileBytes is refused by one line before anything is read.
inline std::string readYamlFile(const std::string& path, const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (fs::is_directory(status)) {
    throw ScenarioError(
        {path + ":0: (file): is a directory, not a " + what + " file (allowed: a YAML file)"});
  }
  if (fs::exists(status) && !fs::is_regular_file(status)) {
    throw ScenarioError({path + ":0: (file): not a regular file (allowed: a YAML file)"});
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError({path + ":0: (file): cannot open the " + what + " file"});
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > kMaxYamlFileBytes) {
    throw ScenarioError({path + ":0: (file): " + std::to_string(size) +
                         " bytes (allowed: at most " + std::to_string(kMaxYamlFileBytes) +
                         " bytes)"});
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace aerobull::scenarios
