// SCHED_FIFO and mlockall: a clear one-line warning and normal priority when the system does not
// permit them, the previous policy back when the scope ends. Each case runs in a forked child
// (gtest death-test machinery) so that dropping privileges and locking memory do not leak into
// the other tests.
#include <gtest/gtest.h>
#include <linux/capability.h>
#include <pthread.h>
#include <sched.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "aerobull/hw/realtime.hpp"

namespace aerobull::hw {
namespace {

/// Exit codes of the child, one per failed check, so a failure names what went wrong.
enum ChildExit : int {
  kChildOk = 0,
  kCouldNotDropPrivileges = 10,
  kFifoGranted = 11,
  kMemoryLocked = 12,
  kNoWarning = 13,
  kNotNormalPriority = 14,
  kFifoNotGranted = 15,
  kPolicyNotRestored = 16,
};

/// What an unprivileged user on a stock kernel has: no real-time priority, no locked memory.
/// As root that also takes CAP_SYS_NICE and CAP_IPC_LOCK away, which override the limits.
bool dropRealtimePrivileges() {
  const rlimit none{0, 0};
  if (::setrlimit(RLIMIT_RTPRIO, &none) != 0 || ::setrlimit(RLIMIT_MEMLOCK, &none) != 0) {
    return false;
  }
  __user_cap_header_struct header{_LINUX_CAPABILITY_VERSION_3, 0};
  __user_cap_data_struct data[_LINUX_CAPABILITY_U32S_3] = {};
  if (::syscall(SYS_capget, &header, data) != 0) return false;
  for (const int cap : {CAP_SYS_NICE, CAP_IPC_LOCK}) {
    data[CAP_TO_INDEX(cap)].effective &= ~CAP_TO_MASK(cap);
    data[CAP_TO_INDEX(cap)].permitted &= ~CAP_TO_MASK(cap);
    data[CAP_TO_INDEX(cap)].inheritable &= ~CAP_TO_MASK(cap);
  }
  return ::syscall(SYS_capset, &header, data) == 0;
}

int currentPolicy() {
  int policy = -1;
  sched_param param{};
  ::pthread_getschedparam(::pthread_self(), &policy, &param);
  return policy;
}

[[noreturn]] void refusedCase() {
  if (!dropRealtimePrivileges()) std::_Exit(kCouldNotDropPrivileges);
  const RealtimeScope scope{RealtimeParams{}};
  const RealtimeStatus& status = scope.status();
  if (status.fifo) std::_Exit(kFifoGranted);
  if (status.memory_locked) std::_Exit(kMemoryLocked);
  if (status.warning.empty()) std::_Exit(kNoWarning);
  if (currentPolicy() != SCHED_OTHER) std::_Exit(kNotNormalPriority);
  std::fflush(stderr);
  std::_Exit(kChildOk);
}

[[noreturn]] void permittedCase() {
  {
    RealtimeParams params;
    params.lock_memory = false;  // only the policy is under test here
    const RealtimeScope scope(params);
    if (!scope.status().fifo || currentPolicy() != SCHED_FIFO) std::_Exit(kFifoNotGranted);
  }
  if (currentPolicy() != SCHED_OTHER) std::_Exit(kPolicyNotRestored);
  std::_Exit(kChildOk);
}

bool fifoPermittedHere() {
  sched_param param{};
  param.sched_priority = RealtimeParams{}.fifo_priority;
  int policy = -1;
  sched_param old{};
  ::pthread_getschedparam(::pthread_self(), &policy, &old);
  if (::pthread_setschedparam(::pthread_self(), SCHED_FIFO, &param) != 0) return false;
  ::pthread_setschedparam(::pthread_self(), policy, &old);
  return true;
}

class RealtimeScopeTest : public ::testing::Test {
 protected:
  void SetUp() override { GTEST_FLAG_SET(death_test_style, "threadsafe"); }
};

TEST_F(RealtimeScopeTest, WarnsOnOneLineAndFallsBackWhenNotPermitted) {
  // the one stderr line names both refusals and the consequence (mlockall is skipped rather
  // than refused under AddressSanitizer or ThreadSanitizer, see realtime.cpp)
  const std::string warning =
      "aerobull hw: mlockall (refused \\([^)]*\\)|skipped under (Address|Thread)Sanitizer); "
      "SCHED_FIFO "
      "priority " +
      std::to_string(RealtimeParams{}.fifo_priority) +
      " refused \\([^)]*\\); running at normal priority, expect more jitter than on the vehicle";
  EXPECT_EXIT(refusedCase(), ::testing::ExitedWithCode(kChildOk), warning.c_str());
}

TEST_F(RealtimeScopeTest, GrantsFifoAndRestoresThePolicyWhenPermitted) {
  if (!fifoPermittedHere()) GTEST_SKIP() << "this system does not permit SCHED_FIFO";
  EXPECT_EXIT(permittedCase(), ::testing::ExitedWithCode(kChildOk), "");
}

}  // namespace
}  // namespace aerobull::hw
