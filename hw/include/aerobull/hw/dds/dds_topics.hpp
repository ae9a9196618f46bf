// The PX4 topics of the DDS link, as a ROS 2 node sees them through PX4's uXRCE-DDS bridge
// (PX4 v1.15): DDS topic names ("rt/" + the ROS 2 topic), DDS type names (ROS 2's
// package::msg::dds_::Type_), and the QoS PX4's endpoints use. One table; nothing else in the
// project spells these names.
//
// QoS of PX4's endpoints (PX4 v1.15 src/modules/uxrce_dds_client/utilities.hpp, as summarised in
// hw/idl/README.md): the data writers of fmu/out/* are BEST_EFFORT, TRANSIENT_LOCAL, KEEP_LAST;
// the data readers of fmu/in/* are BEST_EFFORT, VOLATILE, KEEP_LAST with the uORB queue depth
// (dds_topics.yaml). A companion endpoint matches them with BEST_EFFORT (a RELIABLE reader would
// not match PX4's best-effort writers); ROS 2's rmw_qos_profile_sensor_data does the same.
#pragma once

#include <cstdint>
#include <string>

namespace aerobull::hw::dds {

enum class Reliability : std::uint8_t { kBestEffort, kReliable };
enum class Durability : std::uint8_t { kVolatile, kTransientLocal };

/// One endpoint's QoS: reliability, durability, KEEP_LAST history of depth samples.
struct EndpointQos {
  Reliability reliability = Reliability::kBestEffort;
  Durability durability = Durability::kVolatile;
  int depth = 1;
};

/// One topic of the table: names and the QoS of PX4's endpoint on it.
struct TopicSpec {
  const char* topic_name;  ///< DDS topic name, e.g. "rt/fmu/out/vehicle_odometry"
  const char* type_name;   ///< DDS type name, e.g. "px4_msgs::msg::dds_::VehicleOdometry_"
  EndpointQos px4_qos;     ///< what PX4's writer (fmu/out) or reader (fmu/in) uses
};

inline constexpr EndpointQos kPx4WriterQos{Reliability::kBestEffort, Durability::kTransientLocal,
                                           1};
inline constexpr EndpointQos kPx4ReaderQos{Reliability::kBestEffort, Durability::kVolatile, 1};
/// What the companion side and the tests use on every topic: matches both of PX4's kinds.
inline constexpr EndpointQos kCompanionQos{Reliability::kBestEffort, Durability::kVolatile, 1};

// PX4 -> companion
inline constexpr TopicSpec kVehicleOdometry{"rt/fmu/out/vehicle_odometry",
                                            "px4_msgs::msg::dds_::VehicleOdometry_", kPx4WriterQos};
inline constexpr TopicSpec kVehicleStatus{"rt/fmu/out/vehicle_status",
                                          "px4_msgs::msg::dds_::VehicleStatus_", kPx4WriterQos};
// companion -> PX4
inline constexpr TopicSpec kActuatorMotors{"rt/fmu/in/actuator_motors",
                                           "px4_msgs::msg::dds_::ActuatorMotors_", kPx4ReaderQos};
inline constexpr TopicSpec kOffboardControlMode{
    "rt/fmu/in/offboard_control_mode", "px4_msgs::msg::dds_::OffboardControlMode_", kPx4ReaderQos};
/// VehicleCommand's uORB queue is 8 deep (ORB_QUEUE_LENGTH of VehicleCommand.msg).
inline constexpr TopicSpec kVehicleCommand{
    "rt/fmu/in/vehicle_command", "px4_msgs::msg::dds_::VehicleCommand_",
    EndpointQos{Reliability::kBestEffort, Durability::kVolatile, 8}};
/// The motion-capture driver's input to PX4's EKF (px4_ros2 LocalPositionMeasurementInterface).
inline constexpr TopicSpec kVehicleVisualOdometry{
    "rt/fmu/in/vehicle_visual_odometry", "px4_msgs::msg::dds_::VehicleOdometry_", kPx4ReaderQos};

/// The ROS 2 topic name of a DDS topic name ("rt/fmu/out/x" -> "/fmu/out/x").
std::string rosTopicName(const TopicSpec& topic);

// VehicleCommand ids and values the offboard handshake uses (VehicleCommand.msg, MAVLink).
inline constexpr std::uint32_t kVehicleCmdDoSetMode = 176;           ///< VEHICLE_CMD_DO_SET_MODE
inline constexpr std::uint32_t kVehicleCmdComponentArmDisarm = 400;  ///< ..._ARM_DISARM
inline constexpr float kSetModeCustom = 1.0f;        ///< param1: MAV_MODE_FLAG_CUSTOM_MODE_ENABLED
inline constexpr float kPx4MainModeOffboard = 6.0f;  ///< param2: PX4_CUSTOM_MAIN_MODE_OFFBOARD
inline constexpr float kArm = 1.0f;                  ///< param1 of ARM_DISARM
inline constexpr float kDisarm = 0.0f;
/// param2 of ARM_DISARM that forces a disarm in the air (MAVLink's magic number).
inline constexpr float kForceDisarm = 21196.0f;

// VehicleStatus values (VehicleStatus.msg)
inline constexpr std::uint8_t kArmingStateDisarmed = 1;
inline constexpr std::uint8_t kArmingStateArmed = 2;
inline constexpr std::uint8_t kNavigationStateOffboard = 14;

/// Largest DDS domain id with valid RTPS ports on UDP (the RTPS port formula, PB 7400 + DG 250).
inline constexpr int kMaxDomainId = 232;

}  // namespace aerobull::hw::dds
