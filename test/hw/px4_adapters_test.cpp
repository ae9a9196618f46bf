// The PX4 seams of the loop: ActuatorMotors from rotor speeds (NaN -> NaN: disarmed), and
// VehicleOdometry (NED / FRD) to the controller's State (world z-up / body FLU).
#include <gtest/gtest.h>

#include <cmath>

#include "../common/tolerances.hpp"
#include "aerobull/controller/parameters.hpp"
#include "aerobull/hw/hardware_params.hpp"
#include "aerobull/hw/px4_motor_sink.hpp"
#include "aerobull/hw/px4_odometry_source.hpp"
#include "loop_test_support.hpp"

namespace aerobull::hw {
namespace {

using test::RecordingPx4Publisher;

/// Tolerance on a normalised control carried as float32 [-].
constexpr double kControlTol = test::kFloat32RelTol;

TEST(Px4MotorSink, PublishesThrustFractionsAndNanForNoCommand) {
  const controller::VehicleParams vehicle;
  const Px4MotorMapParams map = px4MotorMapFor(vehicle);
  RecordingPx4Publisher publisher;
  Px4MotorSink sink(publisher, map);

  controller::ActuatorCommand command;
  for (int i = 0; i < controller::kNumRotors; ++i) {
    command.rotor_speed_rad_s[static_cast<std::size_t>(i)] =
        map.max_rotor_speed_rad_s * (i + 1) / controller::kNumRotors;
  }
  command.rotor_speed_rad_s[2] = controller::kNoCommand;  // rotor 3 not commanded
  sink.write(command);
  ASSERT_EQ(publisher.published, 1);
  for (int i = 0; i < controller::kNumRotors; ++i) {
    const float control = publisher.last.control[static_cast<std::size_t>(i)];
    if (i == 2) {
      EXPECT_TRUE(std::isnan(control)) << "rotor 3: NaN is PX4's disarmed";
      continue;
    }
    const double ratio = static_cast<double>(i + 1) / controller::kNumRotors;
    EXPECT_NEAR(control, ratio * ratio, kControlTol) << "rotor " << i + 1;
  }
  // outputs no rotor uses stay NaN
  for (int i = controller::kNumRotors; i < Px4ActuatorMotors::kNumControls; ++i) {
    EXPECT_TRUE(std::isnan(publisher.last.control[static_cast<std::size_t>(i)])) << i;
  }
}

TEST(Px4MotorSink, AnOutOfRangeSpeedPublishesNothing) {
  const Px4MotorMapParams map = px4MotorMapFor(controller::VehicleParams{});
  RecordingPx4Publisher publisher;
  Px4MotorSink sink(publisher, map);
  controller::ActuatorCommand command;
  command.rotor_speed_rad_s.fill(2.0 * map.max_rotor_speed_rad_s);
  EXPECT_THROW(sink.write(command), std::out_of_range);
  EXPECT_EQ(publisher.published, 0);
}

Px4VehicleOdometry levelAtOneMetre() {
  Px4VehicleOdometry m;
  m.pose_frame = Px4VehicleOdometry::kPoseFrameNed;
  m.velocity_frame = Px4VehicleOdometry::kVelocityFrameNed;
  m.position = {0.5f, 0.25f, -1.0f};  // 1 m above the origin
  m.q = {1.0f, 0.0f, 0.0f, 0.0f};     // FRD body aligned with NED
  m.velocity = {0.1f, 0.0f, -0.2f};   // north and climbing
  m.angular_velocity = {0.01f, 0.02f, 0.03f};
  return m;
}

TEST(Px4Odometry, NedFrdBecomesWorldZUpAndBodyFlu) {
  controller::State state;
  state.tilt_rad = 0.3;  // the servo's, left alone
  ASSERT_TRUE(stateFromPx4Odometry(levelAtOneMetre(), state));
  // NED -> world z-up: world x = east, y = north, z = up (controller/frames.hpp)
  EXPECT_TRUE(state.p_WB_W.isApprox(Eigen::Vector3d(0.25, 0.5, 1.0), test::kArithmeticRelTol));
  EXPECT_TRUE(state.v_WB_W.isApprox(Eigen::Vector3d(0.0, 0.1, 0.2), test::kFloat32RelTol));
  // FRD aligned with NED: the body faces north (world y), level, so R_WB is +90 deg of yaw
  const Eigen::Matrix3d yaw90 = (Eigen::Matrix3d() << 0, -1, 0, 1, 0, 0, 0, 0, 1).finished();
  EXPECT_TRUE(state.R_WB.isApprox(yaw90, test::kArithmeticRelTol));
  // FRD rates -> FLU: roll rate kept, pitch and yaw rates flip sign
  EXPECT_NEAR(state.w_B.x(), 0.01, test::kFloat32RelTol);
  EXPECT_NEAR(state.w_B.y(), -0.02, test::kFloat32RelTol);
  EXPECT_NEAR(state.w_B.z(), -0.03, test::kFloat32RelTol);
  EXPECT_NEAR(state.tilt_rad, 0.3, test::kExactTol);
}

TEST(Px4Odometry, UnusableMessagesAreRefusedAndCounted) {
  Px4OdometrySource source;
  controller::State state;
  EXPECT_FALSE(source.read(state));  // nothing arrived yet
  Px4VehicleOdometry frd = levelAtOneMetre();
  frd.pose_frame = Px4VehicleOdometry::kPoseFrameFrd;
  source.push(frd);
  EXPECT_FALSE(source.read(state));
  Px4VehicleOdometry unknown = levelAtOneMetre();
  unknown.q[0] = Px4VehicleOdometry::kNan;
  source.push(unknown);
  EXPECT_FALSE(source.read(state));
  EXPECT_EQ(source.unusableMessages(), 2u);
  source.push(levelAtOneMetre());
  EXPECT_TRUE(source.read(state));
  EXPECT_FALSE(source.read(state));  // the same message is not fresh twice
}

}  // namespace
}  // namespace aerobull::hw
