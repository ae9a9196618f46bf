// One status line on stderr, the rule every progress display follows (run, sweep, Slurm wait,
// calibrate): on a terminal it is redrawn in place with '\r' at most every 0.25 s; elsewhere (a
// file, a CI log) it is a plain newline-terminated line at most every 5 s. A milestone the
// caller names (a phase change, the last evaluation, a change of the Slurm tasks' states) is
// drawn at once either way. The wall clock is for display only: it never reaches a simulation
// or its outputs.
#pragma once

#include <chrono>
#include <string>

namespace aerobull::scenarios {

class StatusLine {
 public:
  /// enabled: draw at all (callers pass "stderr is a terminal, or --progress");
  /// live: redraw in place (callers pass whether stderr is a terminal).
  StatusLine(bool enabled, bool live);
  /// Whether a line is due now: enabled, and the interval passed or `milestone`. A caller
  /// builds its text only when this says so, then calls draw().
  bool due(bool milestone = false) const;
  /// Writes `text` (live: over the previous line; otherwise as a line of its own).
  void draw(const std::string& text);
  /// Ends a live line with a newline (if anything was drawn).
  void finish();
  bool enabled() const { return enabled_; }
  bool live() const { return live_; }
  /// Wall seconds since construction (for rates and ETAs on the line).
  double elapsed_s() const;

 private:
  bool enabled_;
  bool live_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace aerobull::scenarios
