// What the two-process SITL tests share (sitl_dds_test.cpp, sitl_dds_push_test.cpp): the PX4
// stand-in on a thread of the test, the companion (`aerobull companion --dds`) as a child
// process, a DDS domain id of the test's PID, and the retry of a flight a host stall spoilt.
#pragma once

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "../../common/private_dds_domain.hpp"
#include "aerobull/hw/monotonic_clock.hpp"
#include "aerobull/process/child_process.hpp"
#include "aerobull/scenarios/sitl/px4_standin.hpp"
#include "sitl_test_support.hpp"

namespace aerobull::scenarios::sitl::test {

/// Longest a test waits for the companion to arm the stand-in [s].
inline constexpr double kArmTimeout_s = 15.0;
/// A whole-host stall the time bounds allow for [s] (the longest seen on the 2-core test
/// machine was ~0.1 s, see sitl_test_support.hpp).
inline constexpr double kHostStall_s = kWallClockSlack_s;
/// Attempts of a case whose flight the guard ended before the fault under test: on this shared
/// 2-core host a stall of the stand-in process (~0.1 s, seen in its plant thread's period
/// statistics) starves the companion of odometry for longer than the guard's 3-cycle hold,
/// which disarms it by design. The in-process SITL never sees this (plant and loop stall
/// together). Each failed attempt is printed with the stall; the case fails when all do.
inline constexpr int kAttempts = 3;

/// A domain id no other test process holds (test/common/private_dds_domain.hpp).
using ::aerobull::test::privateDomainId;

inline StandInParams standInParams() {
  StandInParams params;
  params.domain_id = privateDomainId();
  return params;
}

/// A child process whose stdout and stderr go to a file (through the project's process
/// library, which spawns it without inheriting this process's DDS threads' descriptors).
class Child {
 public:
  Child(const std::vector<std::string>& argv, const std::string& output_path)
      : output_path_(output_path), process_(argv, redirectsTo(output_path)) {}
  /// The exit status once it ended within timeout_s, else nothing (it keeps running).
  std::optional<int> wait(double timeout_s) {
    if (!process_.waitFor(std::chrono::milliseconds(std::lround(timeout_s * 1e3)))) return {};
    return process_.exitCode();
  }
  void kill() { process_.kill(); }
  void terminate() { ::kill(process_.pid(), SIGTERM); }
  std::string output() const {
    std::ifstream in(output_path_);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }

 private:
  static process::Redirects redirectsTo(const std::string& path) {
    process::Redirects redirects;
    redirects.output_path = path;
    return redirects;
  }
  std::string output_path_;
  process::ChildProcess process_;
};

/// The stand-in on its own thread for at most max_s.
class StandInThread {
 public:
  StandInThread(Px4StandIn& stand_in, double max_s)
      : thread_([&stand_in, max_s, this] { result_ = stand_in.run(max_s); }) {}
  ~StandInThread() {
    if (thread_.joinable()) thread_.join();
  }
  StandInThread(const StandInThread&) = delete;
  StandInThread& operator=(const StandInThread&) = delete;
  const StandInResult& join() {
    thread_.join();
    return result_;
  }

 private:
  StandInResult result_;
  std::thread thread_;
};

/// `aerobull companion case1.yaml --dds` against stand_in, flying `mode_args` (e.g. --hover)
/// for duration_s.
inline std::vector<std::string> companionArgs(const Px4StandIn& stand_in, double duration_s,
                                              const std::vector<std::string>& mode_args) {
  std::vector<std::string> argv = {AEROBULL_BINARY,
                                   "companion",
                                   std::string(AEROBULL_SOURCE_DIR) + "/scenarios/case1.yaml",
                                   "--dds",
                                   "--domain-id",
                                   std::to_string(privateDomainId()),
                                   "--tilt-port",
                                   stand_in.tiltPort(),
                                   "--plate-port",
                                   stand_in.platePort(),
                                   "--duration-s",
                                   std::to_string(duration_s)};
  argv.insert(argv.end(), mode_args.begin(), mode_args.end());
  return argv;
}

inline std::string outputPath(const char* name) {
  return "sitl_dds_" + std::string(name) + "_" + std::to_string(::getpid()) + ".log";
}

/// Whether an odometry gap longer than the guard's hold (a host stall) spoilt an attempt: the
/// guard disarmed during the flight. Prints the stand-in's longest plant-thread period as the
/// evidence.
inline bool guardEndedFlight(const std::string& companion_output, const StandInResult& result,
                             int attempt) {
  const bool disarmed = companion_output.find("no fresh state for") != std::string::npos;
  if (disarmed) {
    std::printf(
        "attempt %d: the companion's guard disarmed (odometry gap); the stand-in's longest "
        "plant-thread period was %.1f ms: retrying\n",
        attempt, 1e3 * result.timing.maxPeriod_s());
  }
  return disarmed;
}

/// The companion's summary says it was still flying when its run ended: engaged with PX4, and
/// its guard in its last cycle active or holding (not disarmed). Holding is no fault: the
/// stand-in publishes on its own 4 ms timer, whose phase against the loop's stays where the two
/// started, so when they start nearly in phase a cycle often finds no new sample (the next one
/// finds two): up to 14 % of the cycles held one cycle, never 4 in a row, in a run with no
/// period above 12 ms, and the last cycle is then as likely a held one.
inline bool endedFlying(const std::string& companion_output) {
  return companion_output.find("final_mode=active phase=engaged") != std::string::npos ||
         companion_output.find("final_mode=holding phase=engaged") != std::string::npos;
}

}  // namespace aerobull::scenarios::sitl::test
