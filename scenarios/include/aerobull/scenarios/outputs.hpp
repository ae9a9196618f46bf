// Files of one run, each written atomically (temporary file in the same folder, then rename),
// so a reader never sees half a file and a failed run leaves no partial output.
#pragma once

#include <fstream>
#include <string>

#include "aerobull/scenarios/run_record.hpp"
#include "aerobull/scenarios/scenario.hpp"

namespace aerobull::scenarios {

/// Writes text to path atomically; throws std::runtime_error naming the path on failure.
void writeFileAtomically(const std::string& path, const std::string& text);

/// timeseries.csv: one row per control step, fixed-precision numbers (byte-identical for the
/// same scenario and seed). Needs a record made with RunOptions::keep_samples.
std::string timeseriesCsv(const RunRecord& record);

/// timeseries.csv written row by row while the run goes (the same bytes as timeseriesCsv), so
/// that the samples need not be kept: under a temporary name beside `path`, renamed into place
/// by finish(); destroyed without finish() it removes the temporary file.
class TimeseriesWriter {
 public:
  /// @throws std::runtime_error naming the path when the file cannot be created.
  explicit TimeseriesWriter(const std::string& path);
  ~TimeseriesWriter();
  TimeseriesWriter(const TimeseriesWriter&) = delete;
  TimeseriesWriter& operator=(const TimeseriesWriter&) = delete;

  /// @throws std::runtime_error naming the path when a write fails (disk full).
  void write(const Sample& s);
  /// Writes what is buffered, closes and renames the file into place.
  /// @throws std::runtime_error naming the path on failure.
  void finish();

 private:
  void flushBuffer();

  std::string path_, tmp_;
  std::ofstream out_;
  std::string buffer_;
  bool finished_ = false;
};

/// summary.json: scenario, seed, model hash, one record per phase (fields of DESIGN.md).
std::string summaryJson(const Scenario& scenario, const RunRecord& record,
                        const std::string& model_hash);

/// FNV-1a 64-bit hash of bytes as 16 hex digits: identifies the compiled model a run used.
std::string bytesHash(const void* bytes, std::size_t size);

}  // namespace aerobull::scenarios
