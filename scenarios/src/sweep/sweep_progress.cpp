#include "aerobull/scenarios/sweep/sweep_progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace aerobull::scenarios::sweep {
namespace {
constexpr int kSecondsPerMinute = 60;
}  // namespace

SweepProgress::SweepProgress(bool enabled, std::string label, int total_points)
    : line_(enabled, isatty(STDERR_FILENO) != 0), label_(std::move(label)), total_(total_points) {}

void SweepProgress::update(int done, int unstable) {
  if (line_.due()) draw(done, unstable);
}

void SweepProgress::draw(int done, int unstable) {
  const double wall_s = line_.elapsed_s();
  // ETA from the mean time per point so far; "--:--" until the first point is in
  char eta[32] = "--:--";
  if (done > 0) {
    const int left_s = static_cast<int>(wall_s / done * (total_ - done) + 0.5);
    std::snprintf(eta, sizeof eta, "%d:%02d", left_s / kSecondsPerMinute,
                  left_s % kSecondsPerMinute);
  }
  char text[256];
  std::snprintf(text, sizeof text, "[%s] %d / %d points  %d unstable  ETA %s  (%.0f s)",
                label_.c_str(), done, total_, unstable, eta, wall_s);
  line_.draw(text);
}

void SweepProgress::finish(int done, int unstable) {
  if (!line_.enabled()) return;
  draw(done, unstable);
  line_.finish();
}

}  // namespace aerobull::scenarios::sweep
