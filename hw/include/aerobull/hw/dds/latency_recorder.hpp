// Publish-to-receive latency of one topic between two processes on this machine: the receiver
// subtracts the message's timestamp (the publisher's CLOCK_MONOTONIC at write(), linkTime_us())
// from its own clock on arrival. Both processes read the same clock, so no time sync is needed.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <vector>

namespace aerobull::hw::dds {

struct LatencySummary {
  std::size_t count = 0;
  double median_s = 0.0;
  double p99_s = 0.0;
  double max_s = 0.0;
};

/// Thread-safe: add() from a DDS listener thread, summary() from any other.
class LatencyRecorder {
 public:
  /// Keeps the first capacity samples (2^18: 17 min at 250 Hz, 1 MB); reserved up front so
  /// add() does not allocate.
  explicit LatencyRecorder(std::size_t capacity = std::size_t{1} << 18) : capacity_(capacity) {
    samples_.reserve(capacity);
  }

  /// A sample sent at sent_us and received at received_us (same clock) [us].
  void add(std::uint64_t sent_us, std::uint64_t received_us) {
    const double latency_s =
        received_us > sent_us ? 1e-6 * static_cast<double>(received_us - sent_us) : 0.0;
    const std::lock_guard<std::mutex> lock(mutex_);
    if (samples_.size() < capacity_) samples_.push_back(static_cast<float>(latency_s));
  }

  LatencySummary summary() const {
    std::vector<float> sorted;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      sorted = samples_;
    }
    LatencySummary out;
    out.count = sorted.size();
    if (sorted.empty()) return out;
    std::sort(sorted.begin(), sorted.end());
    const auto at = [&](double q) {
      const auto i = static_cast<std::size_t>(q * static_cast<double>(sorted.size() - 1) + 0.5);
      return static_cast<double>(sorted[std::min(i, sorted.size() - 1)]);
    };
    out.median_s = at(0.5);
    out.p99_s = at(0.99);
    out.max_s = static_cast<double>(sorted.back());
    return out;
  }

 private:
  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::vector<float> samples_;
};

}  // namespace aerobull::hw::dds
