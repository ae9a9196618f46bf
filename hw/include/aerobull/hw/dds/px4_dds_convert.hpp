// Field-for-field copies between the plain px4_msgs mirrors of px4_messages.hpp (what the
// adapters and the controller side use) and the fastddsgen types of hw/idl/ (what goes on the
// wire). No unit or frame changes here: both sides are PX4's NED / FRD; frames.hpp converts.
#pragma once

#include "aerobull/hw/px4_messages.hpp"
#include "px4_msgs/msg/ActuatorMotorsPubSubTypes.h"
#include "px4_msgs/msg/VehicleOdometryPubSubTypes.h"

namespace aerobull::hw::dds {

/// The wire type with every field of mirror; the variances are NaN (unknown), reset_counter 0,
/// quality 0 (unknown) unless given.
px4_msgs::msg::dds_::VehicleOdometry_ toDds(const Px4VehicleOdometry& mirror);
Px4VehicleOdometry fromDds(const px4_msgs::msg::dds_::VehicleOdometry_& message);

px4_msgs::msg::dds_::ActuatorMotors_ toDds(const Px4ActuatorMotors& mirror);
Px4ActuatorMotors fromDds(const px4_msgs::msg::dds_::ActuatorMotors_& message);

}  // namespace aerobull::hw::dds
