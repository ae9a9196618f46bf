// What a sweep keeps of each point (the per-phase metrics, not the time series), and the shard
// files that carry them from `--shard I/N` runs (or Slurm array tasks) to `sweep merge`.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "aerobull/scenarios/multi_message_error.hpp"
#include "aerobull/scenarios/run_record.hpp"
#include "aerobull/scenarios/sweep/grid.hpp"

namespace aerobull::scenarios::sweep {

/// One mode of a point's linearization (analysis::Mode, the figures a map reads).
struct ModeFigures {
  double frequency_Hz = 0.0;
  double damping_ratio = 0.0;
  double growth_rate_per_s = 0.0;  ///< Re s; -inf when deadbeat
  std::string dominant;  ///< the dominant states and shares: "yaw 0.36, yaw integral 0.36"
};

struct PointResult {
  int index = 0;
  std::uint64_t seed = 0;
  std::vector<ParameterValue> values;
  double delta_p_m = 0.0;  ///< measure phase's delta_p [m]
  double l_m = 0.0;        ///< measure phase's plate target [m]
  std::vector<PhaseMetrics> phases;
  Failure failure = Failure::kNone;
  std::string failure_detail;
  bool stable = true;  ///< every phase stable and no failure
  /// With the grid's `stability`: the least-damped modes, least damped first; empty when the
  /// linearization could not be made, and then stability_detail says why.
  std::vector<ModeFigures> modes;
  std::string stability_detail;
};

/// Everything of the grid the outputs need: a merge works from shard files alone, so the grid
/// and base files need not be at hand (or at the same path) where shards are merged.
struct SweepHeader {
  std::string grid;  ///< grid name
  std::string description;
  std::string base;  ///< base scenario name
  std::uint64_t seed = 1;
  std::string measure_phase;
  std::string stability_phase;  ///< empty: no linearization per point
  int stability_modes = 0;      ///< modes kept per point (0 without stability)
  std::vector<std::string> columns;
  std::vector<std::string> phases;  ///< phase names of the base
  int points_total = 0;
  double mass_kg = 0.0;
  std::string model_hash;  ///< FNV-1a of the compiled base scene
  std::string plan_hash;   ///< Grid::plan_hash
};

struct SweepResults {
  SweepHeader header;
  std::vector<PointResult> points;  ///< ordered by index, all of the grid's points
};

SweepHeader headerOf(const Grid& grid, const std::string& model_hash);

/// Points of shard `shard` (0-based) of `shards`: every shards-th point from index shard, so
/// each shard gets a slice of every region of the grid (similar cost per shard).
std::vector<int> shardIndices(int points_total, int shard, int shards);

/// Thrown by merging and shard reading: one line per problem.
class MergeError : public MultiMessageError {
 public:
  using MultiMessageError::MultiMessageError;
};

struct Shard {
  SweepHeader header;
  int shard = 0, shards = 1;
  std::vector<PointResult> points;
};

/// Name of a shard's file inside its folder: shard-I-of-N.json.
std::string shardFileName(int shard, int shards);
/// A shard file's text; numbers at full precision so that a merge reproduces a local run.
std::string shardJson(const Shard& shard);
/// Reads a shard file; throws MergeError naming the file on a malformed one.
Shard loadShard(const std::string& path);
/// All shard files in `dirs` (folders, or shard files); throws MergeError when shards of
/// different grids are mixed, one is missing or duplicated, or points are missing.
SweepResults mergeShards(const std::vector<std::string>& dirs);
/// The same from shards in memory (a one-go local run is one shard of one).
SweepResults mergeShards(const std::vector<Shard>& shards, const std::vector<std::string>& origins);

/// Throws MergeError in one line naming `file` and the first field in which its header differs
/// from the grid's (`its seed is 12, the grid's 11`): a record or shard of another sweep cannot
/// be resumed.
void requireSameSweep(const std::string& file, const SweepHeader& grid, const SweepHeader& record);

/// A local sweep (whole grid or one --shard) keeps each finished point as a record in this
/// folder of its output folder, so that `--resume` computes only the points that are missing.
inline constexpr const char* kPointRecordsFolder = "points";
/// Writes one finished point atomically as its own shard: shard `index` of `points_total`
/// (shard-I-of-N.json, so `sweep merge` reads a full folder of records too).
void writePointRecord(const std::string& dir, const SweepHeader& header, const PointResult& point);
/// The records in `dir` (none when it does not exist), ordered by index; removes the temporary
/// files of records a SIGKILL interrupted. Throws MergeError in one line naming the file and
/// what differs when a record was made by another sweep than `header`'s, or is malformed.
std::vector<PointResult> loadPointRecords(const std::string& dir, const SweepHeader& header);
/// The same for the records of the points `indices` only (one shard's): the other files in
/// `dir`, which other shards of the sweep may be writing now, are neither read nor removed.
std::vector<PointResult> loadPointRecords(const std::string& dir, const SweepHeader& header,
                                          const std::vector<int>& indices);
/// Removes the records of the points `indices` (and their temporary files) from `dir`: one
/// shard starting from zero, in a folder other shards share.
void removePointRecords(const std::string& dir, int points_total, const std::vector<int>& indices);

}  // namespace aerobull::scenarios::sweep
