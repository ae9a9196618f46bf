// SIGINT / SIGTERM for the commands that run for long (run, sweep, companion): the handler only
// records the signal; the loops poll interruptFlag() at step and point granularity and unwind
// normally, so destructors end child processes (ffmpeg, gnuplot) and remove temporary files.
#pragma once

#include <atomic>

namespace aerobull::app {

/// Installs the SIGINT and SIGTERM handlers for its lifetime and restores the previous ones
/// after. A second signal of the same kind ends the process at once (SA_RESETHAND): a user who
/// presses Ctrl-C twice is not kept waiting.
class InterruptHandlers {
 public:
  /// Also run inside the handler, after the flag is set: must be async-signal-safe (e.g. an
  /// atomic store).
  using Hook = void (*)();
  explicit InterruptHandlers(Hook hook = nullptr);
  ~InterruptHandlers();
  InterruptHandlers(const InterruptHandlers&) = delete;
  InterruptHandlers& operator=(const InterruptHandlers&) = delete;
};

/// True once SIGINT or SIGTERM has arrived: what RunOptions::stop and the sweep pool poll.
const std::atomic<bool>& interruptFlag();
/// True once SIGINT or SIGTERM has arrived.
bool interrupted();
/// "SIGINT" or "SIGTERM" (the first that arrived).
const char* interruptName();
/// 128 + the signal, as a shell reports a process that signal ended: 130 (SIGINT), 143 (SIGTERM).
int interruptExitCode();

}  // namespace aerobull::app
