// The sweep's progress line on stderr: points done, unstable ones, ETA, drawn by the StatusLine
// rule (status_line.hpp: live on a terminal; elsewhere a plain line every few seconds and at the
// end). The wall clock is for the display only; nothing of it reaches an output file.
#pragma once

#include <string>

#include "aerobull/scenarios/status_line.hpp"

namespace aerobull::scenarios::sweep {

class SweepProgress {
 public:
  /// enabled: draw at all (callers pass "stderr is a terminal, or --progress").
  SweepProgress(bool enabled, std::string label, int total_points);
  /// Draws when the StatusLine rule says so; not thread-safe (the executor calls it under its
  /// lock).
  void update(int done, int unstable);
  /// Draws the final state and ends the line.
  void finish(int done, int unstable);

 private:
  void draw(int done, int unstable);

  StatusLine line_;
  std::string label_;
  int total_;
};

}  // namespace aerobull::scenarios::sweep
