// Real-time scheduling for the control thread: SCHED_FIFO and locked memory when the system
// permits them (PREEMPT_RT kernel, CAP_SYS_NICE / rtprio limits, CAP_IPC_LOCK / memlock limits),
// a one-line warning and normal priority when it does not.
#pragma once

#include <sched.h>

#include <string>

namespace aerobull::hw {

struct RealtimeParams {
  /// Ask for SCHED_FIFO for the calling thread.
  bool fifo = true;
  /// SCHED_FIFO priority [1..99]. 80: above PREEMPT_RT's interrupt threads (50 by default) so
  /// the loop preempts them, below the kernel's own top-priority watchdog threads (99).
  int fifo_priority = 80;
  /// mlockall(MCL_CURRENT | MCL_FUTURE): no page fault can stall a cycle. Skipped (with a
  /// warning) under AddressSanitizer and ThreadSanitizer, whose terabytes of shadow mappings
  /// cannot be locked (their runtimes make mlockall a no-op that reports success).
  bool lock_memory = true;
};

/// What was granted. warning is one line when something was refused, else empty.
struct RealtimeStatus {
  bool fifo = false;
  bool memory_locked = false;
  std::string warning;
};

/// Applies params to the calling thread for the scope's lifetime and restores the thread's
/// previous policy when it ends (mlockall stays: it is process-wide and harmless). Prints the
/// warning to stderr when anything was refused.
class RealtimeScope {
 public:
  explicit RealtimeScope(const RealtimeParams& params);
  ~RealtimeScope();
  RealtimeScope(const RealtimeScope&) = delete;
  RealtimeScope& operator=(const RealtimeScope&) = delete;

  const RealtimeStatus& status() const { return status_; }

 private:
  RealtimeStatus status_;
  int old_policy_ = SCHED_OTHER;
  sched_param old_param_{};
  bool restore_ = false;
};

}  // namespace aerobull::hw
