// ReferenceGenerator: the delta_p convention of the README ("delta_p"). A push's setpoint is
// delta_p behind the contact point along the push direction; the contact point is where O_B is
// when the EE first touches the wall, and before that touch where O_B would be at touch (the
// wall plane minus the EE reach, at the previous setpoint's height). Plate, pitch and yaw carry
// over from phase to phase until a phase sets them.
#include "aerobull/scenarios/reference_generator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "../common/tolerances.hpp"
#include "aerobull/controller/angles.hpp"
#include "aerobull/scenarios/scenario_loader.hpp"

namespace aerobull::scenarios {
namespace {

using aerobull::test::kAlgebraTol;
using controller::kDegToRad;

// O_B to the EE tip [m], a round number: the convention does not depend on its value
constexpr double kReach_m = 0.3;

Phase waypoint(const Eigen::Vector3d& p) {
  Phase phase;
  phase.duration_s = 5.0;
  phase.waypoint_W_m = p;
  return phase;
}

Phase push(double delta_p_m) {
  Phase phase;
  phase.duration_s = 10.0;
  phase.delta_p_m = delta_p_m;
  return phase;
}

// wall at x = 1.5 m, vertical; standoff at x = 1.0 m, z = 1.2 m; then pushes of 0.4 and 0.6 m
Scenario standoffThenPushes(double inclination_rad = 0.0) {
  Scenario s;
  s.wall.distance_m = 1.5;
  s.wall.pivot_height_m = 1.0;
  s.wall.inclination_rad = inclination_rad;
  s.phases = {waypoint({1.0, 0.0, 1.2}), push(0.4), push(0.6)};
  return s;
}

void expectNear(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const char* what) {
  EXPECT_LT((a - b).norm(), kAlgebraTol)
      << what << ": " << a.transpose() << " vs " << b.transpose();
}

TEST(ReferenceGenerator, WaypointPhasesAreAbsolute) {
  const Scenario s = standoffThenPushes();
  ReferenceGenerator gen(s, kReach_m);
  expectNear(gen.reference(0).p_W, {1.0, 0.0, 1.2}, "before contact");
  gen.onContact({1.2, 0.0, 1.2});
  expectNear(gen.reference(0).p_W, {1.0, 0.0, 1.2}, "after contact");
}

TEST(ReferenceGenerator, BeforeTheFirstTouchTheSetpointIsDeltaPBehindTheExpectedTouch) {
  const Scenario s = standoffThenPushes();
  const ReferenceGenerator gen(s, kReach_m);
  ASSERT_FALSE(gen.contactPoint().has_value());
  // O_B touches when the tip is on the wall plane: x = 1.5 - 0.3, at the standoff's height
  // (not the pivot's): the setpoint is delta_p past that, not delta_p past the wall
  expectNear(gen.reference(1).p_W, {1.2 + 0.4, 0.0, 1.2}, "push 0.4");
  expectNear(gen.reference(2).p_W, {1.2 + 0.6, 0.0, 1.2}, "push 0.6");
}

TEST(ReferenceGenerator, AfterTheFirstTouchTheSetpointIsDeltaPBehindTheLatchedContact) {
  const Scenario s = standoffThenPushes();
  ReferenceGenerator gen(s, kReach_m);
  // the real touch is off the prediction (spring, attitude, estimate): the latch wins
  const Eigen::Vector3d touch(1.23, 0.01, 1.18);
  gen.onContact(touch);
  ASSERT_TRUE(gen.contactPoint().has_value());
  expectNear(*gen.contactPoint(), touch, "latched");
  expectNear(gen.reference(1).p_W, touch + Eigen::Vector3d(0.4, 0.0, 0.0), "push 0.4");
  // later touches (bounces, the next push) do not move it: every push measures from the first
  gen.onContact({1.4, 0.0, 1.0});
  expectNear(*gen.contactPoint(), touch, "latched once");
  expectNear(gen.reference(2).p_W, touch + Eigen::Vector3d(0.6, 0.0, 0.0), "push 0.6");
}

TEST(ReferenceGenerator, OnAnInclinedWallDeltaPRunsAlongItsInwardNormal) {
  const double incl = 20.0 * kDegToRad;
  const Scenario s = standoffThenPushes(incl);
  const Eigen::Vector3d n(std::cos(incl), 0.0, -std::sin(incl));
  expectNear(pushDirection_W(s.wall), n, "push direction");
  ReferenceGenerator gen(s, kReach_m);
  // expected touch: from the standoff along n until the tip is on the plane through the pivot
  const Eigen::Vector3d standoff(1.0, 0.0, 1.2), pivot(1.5, 0.0, 1.0);
  const Eigen::Vector3d expected_touch = standoff + ((pivot - standoff).dot(n) - kReach_m) * n;
  EXPECT_NEAR((expected_touch + kReach_m * n - pivot).dot(n), 0.0, kAlgebraTol)
      << "the tip lies on the wall plane";
  expectNear(gen.reference(1).p_W, expected_touch + 0.4 * n, "before contact");
  const Eigen::Vector3d touch(1.25, 0.0, 1.19);
  gen.onContact(touch);
  expectNear(gen.reference(2).p_W, touch + 0.6 * n, "after contact");
}

TEST(ReferenceGenerator, PlatePitchAndYawCarryOverUntilAPhaseSetsThem) {
  const std::string models = std::string(AEROBULL_SOURCE_DIR) + "/models";
  const Scenario s =
      parseScenario(R"(name: t
scene: scenes/pushing.xml
initial: {position_m: [0, 0, 1], yaw_deg: 10, plate_m: 0.05}
phases:
  - {name: up, duration_s: 2, waypoint_m: [0, 0, 1]}
  - {name: tilt, duration_s: 2, waypoint_m: [1, 0, 1], plate_m: 0.1, pitch_deg: 5}
  - {name: touch, duration_s: 3, delta_p_m: 0.4}
  - {name: turn, duration_s: 3, delta_p_m: 0.6, yaw_deg: -20}
  - {name: last, duration_s: 3, delta_p_m: 0.8, plate_m: 0.0}
)",
                    "t.yaml", std::string(AEROBULL_SOURCE_DIR) + "/scenarios", models);
  const ReferenceGenerator gen(s, kReach_m);
  struct Expected {
    double plate_m, pitch_deg, yaw_deg;
  };
  // initial plate and yaw hold until set; pitch starts level
  const Expected expected[] = {
      {0.05, 0.0, 10.0}, {0.1, 5.0, 10.0}, {0.1, 5.0, 10.0}, {0.1, 5.0, -20.0}, {0.0, 5.0, -20.0}};
  for (int i = 0; i < 5; ++i) {
    const controller::Reference ref = gen.reference(i);
    EXPECT_NEAR(ref.plate_position_m, expected[i].plate_m, kAlgebraTol) << "phase " << i;
    EXPECT_NEAR(ref.pitch_rad, expected[i].pitch_deg * kDegToRad, kAlgebraTol) << "phase " << i;
    EXPECT_NEAR(ref.yaw_rad, expected[i].yaw_deg * kDegToRad, kAlgebraTol) << "phase " << i;
  }
}

}  // namespace
}  // namespace aerobull::scenarios
