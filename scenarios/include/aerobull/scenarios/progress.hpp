// Progress of one run on stderr: sim time, phase, real-time factor, drawn by the StatusLine
// rule (status_line.hpp: live on a terminal; elsewhere a plain line every few seconds and at
// each phase change).
#pragma once

#include <string>

#include "aerobull/scenarios/status_line.hpp"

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
  StatusLine line_;
  int last_phase_ = -1;
  std::string label_;
  double total_sim_s_;
};

}  // namespace aerobull::scenarios
