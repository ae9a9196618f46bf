// The SCHED_FIFO priority of the SITL processes' DDS receive threads, shared by the companion
// rig and the PX4 stand-in.
#pragma once

namespace aerobull::scenarios::sitl {

/// How far below the loop's (or the plant thread's) SCHED_FIFO priority the DDS receive threads
/// run: the odometry callback must not wait behind the builds of a shared host, and must not
/// preempt the loop either.
inline constexpr int kDdsBelowLoopPriority = 10;

}  // namespace aerobull::scenarios::sitl
