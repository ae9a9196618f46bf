#include "aerobull/hw/dds/px4_dds_convert.hpp"

#include <limits>

namespace aerobull::hw::dds {

using px4_msgs::msg::dds_::ActuatorMotors_;
using px4_msgs::msg::dds_::VehicleOdometry_;

VehicleOdometry_ toDds(const Px4VehicleOdometry& mirror) {
  constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
  VehicleOdometry_ m;
  m.timestamp(mirror.timestamp);
  m.timestamp_sample(mirror.timestamp_sample);
  m.pose_frame(mirror.pose_frame);
  m.position(mirror.position);
  m.q(mirror.q);
  m.velocity_frame(mirror.velocity_frame);
  m.velocity(mirror.velocity);
  m.angular_velocity(mirror.angular_velocity);
  m.position_variance({kNan, kNan, kNan});
  m.orientation_variance({kNan, kNan, kNan});
  m.velocity_variance({kNan, kNan, kNan});
  m.reset_counter(0);
  m.quality(0);
  return m;
}

Px4VehicleOdometry fromDds(const VehicleOdometry_& m) {
  Px4VehicleOdometry mirror;
  mirror.timestamp = m.timestamp();
  mirror.timestamp_sample = m.timestamp_sample();
  mirror.pose_frame = m.pose_frame();
  mirror.position = m.position();
  mirror.q = m.q();
  mirror.velocity_frame = m.velocity_frame();
  mirror.velocity = m.velocity();
  mirror.angular_velocity = m.angular_velocity();
  return mirror;
}

ActuatorMotors_ toDds(const Px4ActuatorMotors& mirror) {
  ActuatorMotors_ m;
  m.timestamp(mirror.timestamp);
  m.timestamp_sample(mirror.timestamp_sample);
  m.reversible_flags(mirror.reversible_flags);
  m.control(mirror.control);
  return m;
}

Px4ActuatorMotors fromDds(const ActuatorMotors_& m) {
  Px4ActuatorMotors mirror;
  mirror.timestamp = m.timestamp();
  mirror.timestamp_sample = m.timestamp_sample();
  mirror.reversible_flags = m.reversible_flags();
  mirror.control = m.control();
  return mirror;
}

}  // namespace aerobull::hw::dds
