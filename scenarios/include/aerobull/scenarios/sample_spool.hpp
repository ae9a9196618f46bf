// The samples of the phase a run is in, for its metrics at the phase's end, in bounded memory:
// the first kSamplesInMemory of them in memory, the rest in an unlinked temporary file, so that
// an hour-long phase holds the resident memory of a short one (and an interrupted or killed run
// leaves no file behind: the file has no name from the moment it is created).
#pragma once

#include <cstddef>
#include <cstdio>
#include <functional>
#include <vector>

#include "aerobull/scenarios/run_record.hpp"

namespace aerobull::scenarios {

class SampleSpool {
 public:
  /// Samples kept in memory before the temporary file is used: 65536 x 232 bytes = 15 MB,
  /// 262 s at 250 Hz, longer than any shipped scenario's phase (which therefore never writes).
  static constexpr std::size_t kSamplesInMemory = 65536;
  static_assert((kSamplesInMemory & (kSamplesInMemory - 1)) == 0, "a power of two (append)");

  SampleSpool() = default;
  ~SampleSpool();
  SampleSpool(const SampleSpool&) = delete;
  SampleSpool& operator=(const SampleSpool&) = delete;

  /// @throws std::runtime_error naming the folder when the temporary file (in TMPDIR, else
  /// /tmp) cannot be created or written (disk full).
  void append(const Sample& s);
  /// Calls `visit` with every sample appended since the last clear(), in order.
  /// @throws std::runtime_error when the temporary file cannot be read back.
  void forEach(const std::function<void(const Sample&)>& visit);
  /// Forgets every sample (the file is truncated, the memory kept for the next phase).
  void clear();
  std::size_t size() const { return spilled_ + memory_.size(); }

 private:
  void spill();

  std::vector<Sample> memory_;
  std::FILE* file_ = nullptr;  ///< created at the first spill
  std::size_t spilled_ = 0;    ///< samples in file_
};

}  // namespace aerobull::scenarios
