#include "aerobull/scenarios/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace aerobull::scenarios {

ProgressLine::ProgressLine(bool enabled, std::string label, double total_sim_s)
    : ProgressLine(enabled, isatty(STDERR_FILENO) != 0, std::move(label), total_sim_s) {}

ProgressLine::ProgressLine(bool enabled, bool live, std::string label, double total_sim_s)
    : line_(enabled, live), label_(std::move(label)), total_sim_s_(total_sim_s) {}

void ProgressLine::update(double sim_s, int phase_index, const std::string& phase_name) {
  if (!line_.due(phase_index != last_phase_)) return;
  last_phase_ = phase_index;
  const double wall_s = line_.elapsed_s();
  const double rtf = wall_s > 0.0 ? sim_s / wall_s : 0.0;
  char text[256];
  if (line_.live()) {
    std::snprintf(text, sizeof text, "[%s] t = %7.2f / %.1f s  phase %d %-16s  %5.1fx real time",
                  label_.c_str(), sim_s, total_sim_s_, phase_index + 1, phase_name.c_str(), rtf);
  } else {
    std::snprintf(text, sizeof text, "[%s] t = %.2f / %.1f s  phase %d %s  %.1fx real time",
                  label_.c_str(), sim_s, total_sim_s_, phase_index + 1, phase_name.c_str(), rtf);
  }
  line_.draw(text);
}

void ProgressLine::finish() { line_.finish(); }

}  // namespace aerobull::scenarios
