#include "aerobull/scenarios/sweep/sweep_result.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <regex>
#include <set>

#include "../phase_metrics_json.hpp"
#include "aerobull/scenarios/outputs.hpp"
#include "modes_json.hpp"

namespace aerobull::scenarios::sweep {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

constexpr const char* kFormat = "aerobull-sweep-shard/1";

ordered_json headerJson(const SweepHeader& h) {
  return {{"grid", h.grid},
          {"description", h.description},
          {"base", h.base},
          {"seed", h.seed},
          {"measure_phase", h.measure_phase},
          {"stability_phase", h.stability_phase},
          {"stability_modes", h.stability_modes},
          {"columns", h.columns},
          {"phases", h.phases},
          {"points_total", h.points_total},
          {"mass_kg", h.mass_kg},
          {"model_hash", h.model_hash},
          {"plan_hash", h.plan_hash}};
}

SweepHeader headerFrom(const ordered_json& j) {
  SweepHeader h;
  h.grid = j.at("grid");
  h.description = j.at("description");
  h.base = j.at("base");
  h.seed = j.at("seed");
  h.measure_phase = j.at("measure_phase");
  h.stability_phase = j.at("stability_phase");
  h.stability_modes = j.at("stability_modes");
  h.columns = j.at("columns").get<std::vector<std::string>>();
  h.phases = j.at("phases").get<std::vector<std::string>>();
  h.points_total = j.at("points_total");
  h.mass_kg = j.at("mass_kg");
  h.model_hash = j.at("model_hash");
  h.plan_hash = j.at("plan_hash");
  return h;
}

bool sameGrid(const SweepHeader& a, const SweepHeader& b) { return headerJson(a) == headerJson(b); }

}  // namespace

ordered_json modesJson(const std::vector<ModeFigures>& modes, bool micro) {
  const auto number = [micro](double v) { return micro ? roundedToMicro(v) : exactOrNull(v); };
  ordered_json out = ordered_json::array();
  for (const ModeFigures& m : modes) {
    out.push_back({{"frequency_Hz", number(m.frequency_Hz)},
                   {"damping_ratio", number(m.damping_ratio)},
                   {"growth_rate_per_s", number(m.growth_rate_per_s)},
                   {"dominant", m.dominant}});
  }
  return out;
}

std::vector<ModeFigures> modesFromJson(const ordered_json& j) {
  std::vector<ModeFigures> out;
  for (const auto& m : j) {
    // a deadbeat mode's growth rate is -inf, written as null
    const double growth = m.at("growth_rate_per_s").is_null()
                              ? -std::numeric_limits<double>::infinity()
                              : m.at("growth_rate_per_s").get<double>();
    out.push_back({numberOrNan(m.at("frequency_Hz")), numberOrNan(m.at("damping_ratio")), growth,
                   m.at("dominant")});
  }
  return out;
}

SweepHeader headerOf(const Grid& grid, const std::string& model_hash) {
  SweepHeader h;
  h.grid = grid.name;
  h.description = grid.description;
  h.base = grid.points.empty() ? "" : grid.points.front().scenario.name;
  h.seed = grid.seed;
  h.measure_phase = grid.measure_phase;
  if (grid.stability) {
    h.stability_phase = grid.stability->phase;
    h.stability_modes = grid.stability->modes;
  }
  h.columns = grid.columns;
  if (!grid.points.empty()) {
    for (const Phase& p : grid.points.front().scenario.phases) h.phases.push_back(p.name);
  }
  h.points_total = static_cast<int>(grid.points.size());
  h.mass_kg = grid.mass_kg;
  h.model_hash = model_hash;
  h.plan_hash = grid.plan_hash;
  return h;
}

std::vector<int> shardIndices(int points_total, int shard, int shards) {
  std::vector<int> out;
  for (int i = shard; i < points_total; i += shards) out.push_back(i);
  return out;
}

std::string shardFileName(int shard, int shards) {
  return "shard-" + std::to_string(shard) + "-of-" + std::to_string(shards) + ".json";
}

std::string shardJson(const Shard& shard) {
  ordered_json j;
  j["format"] = kFormat;
  j["header"] = headerJson(shard.header);
  j["shard"] = shard.shard;
  j["shards"] = shard.shards;
  ordered_json points = ordered_json::array();
  for (const PointResult& p : shard.points) {
    ordered_json values = ordered_json::object();
    for (const ParameterValue& v : p.values) values[v.name] = v.text;
    ordered_json phases = ordered_json::array();
    for (const PhaseMetrics& m : p.phases)
      phases.push_back(phaseMetricsJson(m, PhaseJsonPrecision::kFull));
    points.push_back({{"point", p.index},
                      {"seed", p.seed},
                      {"values", values},
                      {"delta_p_m", exactOrNull(p.delta_p_m)},
                      {"l_m", p.l_m},
                      {"failure", failureName(p.failure)},
                      {"failure_detail", p.failure_detail},
                      {"stable", p.stable},
                      {"phases", phases},
                      {"modes", modesJson(p.modes, false)},
                      {"stability_detail", p.stability_detail}});
  }
  j["points"] = points;
  // nlohmann writes doubles with the shortest text that reads back to the same bits
  return j.dump(1) + "\n";
}

Shard loadShard(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw MergeError({path + ": cannot open the shard file"});
  try {
    const ordered_json j = ordered_json::parse(in);
    if (j.value("format", "") != kFormat) {
      throw std::runtime_error(std::string("not a shard file (format ") + kFormat + " expected)");
    }
    Shard s;
    s.header = headerFrom(j.at("header"));
    s.shard = j.at("shard");
    s.shards = j.at("shards");
    for (const auto& p : j.at("points")) {
      PointResult r;
      r.index = p.at("point");
      r.seed = p.at("seed");
      for (const auto& [name, text] : p.at("values").items()) r.values.push_back({name, text});
      r.delta_p_m = numberOrNan(p.at("delta_p_m"));
      r.l_m = p.at("l_m");
      r.failure = failureFromName(p.at("failure"));
      r.failure_detail = p.at("failure_detail");
      r.stable = p.at("stable");
      for (const auto& m : p.at("phases")) r.phases.push_back(phaseMetricsFromJson(m));
      r.modes = modesFromJson(p.at("modes"));
      r.stability_detail = p.at("stability_detail");
      s.points.push_back(std::move(r));
    }
    return s;
  } catch (const MergeError&) {
    throw;
  } catch (const std::exception& e) {
    throw MergeError({path + ": malformed shard file: " + e.what()});
  }
}

SweepResults mergeShards(const std::vector<Shard>& shards,
                         const std::vector<std::string>& origins) {
  std::vector<std::string> errors;
  if (shards.empty()) throw MergeError({"merge: no shard files (shard-I-of-N.json) found"});
  const Shard& first = shards.front();
  std::map<int, std::string> seen;  // shard index -> origin
  for (std::size_t k = 0; k < shards.size(); ++k) {
    const Shard& s = shards[k];
    if (!sameGrid(s.header, first.header) || s.shards != first.shards) {
      errors.push_back(origins[k] + ": shard of a different sweep (grid " + s.header.grid +
                       ", plan " + s.header.plan_hash + ", " + std::to_string(s.shards) +
                       " shards) than " + origins[0] + " (grid " + first.header.grid + ", plan " +
                       first.header.plan_hash + ", " + std::to_string(first.shards) + " shards)");
      continue;
    }
    if (!seen.emplace(s.shard, origins[k]).second) {
      errors.push_back(origins[k] + ": shard " + std::to_string(s.shard) + " of " +
                       std::to_string(s.shards) + " also in " + seen[s.shard]);
    }
  }
  for (int i = 0; errors.empty() && i < first.shards; ++i) {
    if (!seen.count(i)) {
      errors.push_back("merge: shard " + std::to_string(i) + " of " + std::to_string(first.shards) +
                       " is missing (" + shardFileName(i, first.shards) + ")");
    }
  }
  if (!errors.empty()) throw MergeError(errors);

  SweepResults out;
  out.header = first.header;
  std::vector<const PointResult*> by_index(static_cast<std::size_t>(first.header.points_total),
                                           nullptr);
  for (std::size_t k = 0; k < shards.size(); ++k) {
    for (const PointResult& p : shards[k].points) {
      if (p.index < 0 || p.index >= first.header.points_total ||
          p.index % first.shards != shards[k].shard) {
        errors.push_back(origins[k] + ": point " + std::to_string(p.index) +
                         " does not belong to this shard");
      } else {
        by_index[static_cast<std::size_t>(p.index)] = &p;
      }
    }
  }
  for (std::size_t i = 0; i < by_index.size(); ++i) {
    if (!by_index[i]) {
      errors.push_back("merge: point " + std::to_string(i) + " is missing from shard " +
                       std::to_string(static_cast<int>(i) % first.shards));
    }
  }
  if (!errors.empty()) throw MergeError(errors);
  for (const PointResult* p : by_index) out.points.push_back(*p);
  return out;
}

SweepResults mergeShards(const std::vector<std::string>& dirs) {
  static const std::regex kName(R"(shard-\d+-of-\d+\.json)");
  std::vector<Shard> shards;
  std::vector<std::string> origins;
  for (const std::string& d : dirs) {
    std::vector<fs::path> files;
    if (fs::is_directory(d)) {
      for (const auto& e : fs::directory_iterator(d)) {
        if (std::regex_match(e.path().filename().string(), kName)) files.push_back(e.path());
      }
      if (files.empty()) throw MergeError({d + ": no shard files (shard-I-of-N.json) here"});
    } else if (fs::is_regular_file(d)) {
      files.push_back(d);
    } else {
      throw MergeError({d + ": no such folder or file"});
    }
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files) {
      shards.push_back(loadShard(f.string()));
      origins.push_back(f.string());
    }
  }
  return mergeShards(shards, origins);
}

void requireSameSweep(const std::string& file, const SweepHeader& grid, const SweepHeader& record) {
  const ordered_json a = headerJson(grid), b = headerJson(record);
  for (const auto& [key, value] : a.items()) {
    if (b.at(key) != value) {
      throw MergeError({file + ": made by another sweep: its " + key + " is " + b.at(key).dump() +
                        ", the grid's " + value.dump() +
                        " (allowed: --resume with the grid that made it, or another --out)"});
    }
  }
}

void writePointRecord(const std::string& dir, const SweepHeader& header, const PointResult& point) {
  const Shard record{header, point.index, header.points_total, {point}};
  writeFileAtomically((fs::path(dir) / shardFileName(point.index, header.points_total)).string(),
                      shardJson(record));
}

namespace {

// one record file, checked against the sweep that reads it
PointResult loadPointRecord(const fs::path& f, const SweepHeader& header) {
  Shard record = loadShard(f.string());
  requireSameSweep(f.string(), header, record.header);
  if (record.shards != header.points_total || record.points.size() != 1 ||
      record.points.front().index != record.shard ||
      f.filename() != shardFileName(record.shard, record.shards)) {
    throw MergeError({f.string() + ": not a point record (allowed: one point, shard-I-of-N.json "
                                   "with I its index and N the grid's point count)"});
  }
  return std::move(record.points.front());
}

// the temporary file writeFileAtomically writes a record under; m[1] is the record's name
const std::regex& temporaryRecordName() {
  static const std::regex kTemporary(R"(\.(shard-\d+-of-\d+\.json)\.tmp\d+)");
  return kTemporary;
}

void removePointRecordTemporaries(const std::string& dir, int points_total,
                                  const std::vector<int>& indices) {
  std::set<std::string> names;
  for (int i : indices) names.insert(shardFileName(i, points_total));
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    std::smatch m;
    const std::string file = e.path().filename().string();
    if (std::regex_match(file, m, temporaryRecordName()) && names.count(m[1]) > 0) {
      fs::remove(e.path(), ec);
    }
  }
}

}  // namespace

std::vector<PointResult> loadPointRecords(const std::string& dir, const SweepHeader& header) {
  static const std::regex kName(R"(shard-\d+-of-\d+\.json)");
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (std::regex_match(name, kName)) files.push_back(e.path());
    if (std::regex_match(name, temporaryRecordName())) fs::remove(e.path(), ec);
  }
  std::sort(files.begin(), files.end());
  std::map<int, PointResult> by_index;
  for (const fs::path& f : files) {
    PointResult point = loadPointRecord(f, header);
    by_index[point.index] = std::move(point);
  }
  std::vector<PointResult> out;
  for (auto& [index, point] : by_index) out.push_back(std::move(point));
  return out;
}

std::vector<PointResult> loadPointRecords(const std::string& dir, const SweepHeader& header,
                                          const std::vector<int>& indices) {
  std::vector<int> sorted = indices;
  std::sort(sorted.begin(), sorted.end());
  std::vector<PointResult> out;
  for (int i : sorted) {
    const fs::path f = fs::path(dir) / shardFileName(i, header.points_total);
    std::error_code ec;
    if (fs::is_regular_file(f, ec)) out.push_back(loadPointRecord(f, header));
  }
  // the temporary files of these records only: a SIGKILL left them, no other shard writes them
  removePointRecordTemporaries(dir, header.points_total, sorted);
  return out;
}

void removePointRecords(const std::string& dir, int points_total, const std::vector<int>& indices) {
  std::error_code ec;
  for (int i : indices) fs::remove(fs::path(dir) / shardFileName(i, points_total), ec);
  removePointRecordTemporaries(dir, points_total, indices);
}

}  // namespace aerobull::scenarios::sweep
