// A servo that stops answering (cut cable, lost power) is detected and reported within
// a few cycles: the driver's reply monitor declares it lost after lost_after_missed_replies
// consecutive misses, one read per 4 ms cycle.
#include <gtest/gtest.h>

#include <string>

#include "sitl_test_support.hpp"

namespace aerobull::scenarios::sitl {
namespace {

/// The fault starts at the end of this cycle (0.5 s in, the hover settled) [-].
constexpr std::uint64_t kFaultCycle = 125;
constexpr double kRun_s = 1.5;

enum class Servo { kTilt, kPlate };

SitlResult flyWithDeadServo(Servo servo, int& lost_after) {
  const Scenario scenario = test::hoverScenario();
  SitlOptions options = test::quietOptions();
  options.reference.hover = true;
  options.on_cycle = [servo](const hw::CycleRecord& record, SitlRig& rig) {
    if (record.cycle != kFaultCycle) return;
    hw::EmulatorFaults dead;
    dead.no_answer = true;
    if (servo == Servo::kTilt) {
      rig.tiltEmulator().setFaults(dead);
    } else {
      rig.plateEmulator().setFaults(dead);
    }
  };
  SitlRig rig(scenario, options);
  lost_after = servo == Servo::kTilt ? rig.hardware().tilt_servo.monitor.lost_after_missed_replies
                                     : rig.hardware().plate_servo.monitor.lost_after_missed_replies;
  return rig.run(kRun_s);
}

void expectReportedWithinFewCycles(const SitlResult& result, int lost_after,
                                   const std::string& device) {
  // the first fault of this servo after the injection (a host stall may have caused a
  // transient one before)
  const SitlEvent* found = nullptr;
  for (const SitlEvent& event : result.device_faults) {
    if (event.cycle > kFaultCycle && event.text.find(device) != std::string::npos) {
      found = &event;
      break;
    }
  }
  ASSERT_NE(found, nullptr) << "no fault reported for " << device;
  const SitlEvent& fault = *found;
  std::printf("fault at cycle %llu reported at cycle %llu: %s\n",
              static_cast<unsigned long long>(kFaultCycle),
              static_cast<unsigned long long>(fault.cycle), fault.text.c_str());
  EXPECT_NE(fault.text.find(device), std::string::npos) << fault.text;
  EXPECT_NE(fault.text.find("lost"), std::string::npos) << fault.text;
  // the first read after the fault is the first miss: lost exactly lost_after cycles later,
  // one more allowed for a request already in flight when the fault began
  EXPECT_GE(fault.cycle, kFaultCycle + static_cast<std::uint64_t>(lost_after));
  EXPECT_LE(fault.cycle, kFaultCycle + static_cast<std::uint64_t>(lost_after) + 1);
  // reported in the loop's events too, and the run is not ok
  bool in_events = false;
  for (const SitlEvent& event : result.events) in_events = in_events || event.text == fault.text;
  EXPECT_TRUE(in_events);
  // still dead at the end, so the run is not ok (a host stall under a loaded sanitizer
  // build may have made the other servo miss its 2 ms deadline too: it may be listed first)
  bool dead_at_end = false;
  for (const std::string& faulty : result.devices_faulty_at_end) {
    dead_at_end = dead_at_end || faulty.find(device) != std::string::npos;
  }
  EXPECT_TRUE(dead_at_end) << "not among the devices faulty at the end: " << device;
  EXPECT_FALSE(result.ok());
  // a dead servo is not a reason to fall out of the sky: the loop keeps flying on the last
  // read-back
  EXPECT_EQ(result.failure, Failure::kNone) << result.failure_detail;
  EXPECT_EQ(result.loop.final_mode, hw::GuardMode::kActive);
}

TEST(Sitl, TiltServoNotAnsweringIsReportedWithinAFewCycles) {
  int lost_after = 0;
  const SitlResult result = flyWithDeadServo(Servo::kTilt, lost_after);
  expectReportedWithinFewCycles(result, lost_after, "AX-12A ID 1 (tilt)");
}

TEST(Sitl, PlateServoNotAnsweringIsReportedWithinAFewCycles) {
  int lost_after = 0;
  const SitlResult result = flyWithDeadServo(Servo::kPlate, lost_after);
  expectReportedWithinFewCycles(result, lost_after, "XL430-W250 ID 2 (plate)");
}

}  // namespace
}  // namespace aerobull::scenarios::sitl
