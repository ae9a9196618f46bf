#include "aerobull/scenarios/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace aerobull::scenarios {
namespace {
constexpr double kRedrawInterval_s = 0.25;  // live line on a terminal
constexpr double kLogInterval_s = 5.0;      // plain lines into a file or log
}  // namespace

ProgressLine::ProgressLine(bool enabled, std::string label, double total_sim_s)
    : ProgressLine(enabled, isatty(STDERR_FILENO) != 0, std::move(label), total_sim_s) {}

ProgressLine::ProgressLine(bool enabled, bool live, std::string label, double total_sim_s)
    : enabled_(enabled),
      live_(live),
      label_(std::move(label)),
      total_sim_s_(total_sim_s),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

void ProgressLine::update(double sim_s, int phase_index, const std::string& phase_name) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const bool new_phase = phase_index != last_phase_;
  const double since_s = std::chrono::duration<double>(now - last_draw_).count();
  if (live_ ? since_s < kRedrawInterval_s : (!new_phase && since_s < kLogInterval_s)) return;
  last_draw_ = now;
  last_phase_ = phase_index;
  const double wall_s = std::chrono::duration<double>(now - start_).count();
  const double rtf = wall_s > 0.0 ? sim_s / wall_s : 0.0;
  if (live_) {
    std::fprintf(stderr, "\r[%s] t = %7.2f / %.1f s  phase %d %-16s  %5.1fx real time ",
                 label_.c_str(), sim_s, total_sim_s_, phase_index + 1, phase_name.c_str(), rtf);
    drawn_ = true;
  } else {
    std::fprintf(stderr, "[%s] t = %.2f / %.1f s  phase %d %s  %.1fx real time\n", label_.c_str(),
                 sim_s, total_sim_s_, phase_index + 1, phase_name.c_str(), rtf);
  }
  std::fflush(stderr);
}

void ProgressLine::finish() {
  if (drawn_) std::fputc('\n', stderr);
  drawn_ = false;
}

}  // namespace aerobull::scenarios
