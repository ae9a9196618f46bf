// Progress on stderr: sim time, phase, real-time factor. On a terminal one live line redrawn
// with a carriage return; elsewhere (a file, a CI log) one plain newline-terminated line every
// few seconds and at each phase change. The wall clock is used for display only, never in the
// simulation or its outputs.
#pragma once

#include <chrono>
#include <string>

namespace aerobull::scenarios {

class ProgressLine {
 public:
  /// enabled: draw at all (callers pass "stderr is a terminal, or --progress").
  /// live: redraw one line with '\r' (default: whether stderr is a terminal).
  ProgressLine(bool enabled, std::string label, double total_sim_s);
  ProgressLine(bool enabled, bool live, std::string label, double total_sim_s);
  void update(double sim_s, int phase_index, const std::string& phase_name);
  /// Ends the line with a newline (if anything was drawn).
  void finish();

 private:
  bool enabled_;
  bool live_;
  bool drawn_ = false;
  int last_phase_ = -1;
  std::string label_;
  double total_sim_s_;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace aerobull::scenarios
