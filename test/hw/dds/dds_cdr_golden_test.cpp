// Round trip of every px4_msgs type of hw/idl/ through the fastddsgen code, against golden
// serialized bytes computed here, independently of Fast CDR, from the IDL layout:
//   XCDR1 (plain CDR, OMG DDS-XTypes 1.3 sec. 7.4.1.1 / CORBA CDR): the 4-byte encapsulation
//   header 00 01 00 00 (CDR_LE, options 0), then the fields in IDL order, each primitive aligned
//   to its own size (1, 2, 4, 8) relative to the first byte after the header, little-endian;
//   arrays are their elements in order, no length; boolean and octet are 1 byte.
// The byte counts below are worked out by hand from the IDL (comments show the sums).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <type_traits>
#include <vector>

#include "px4_msgs/msg/ActuatorMotorsPubSubTypes.h"
#include "px4_msgs/msg/OffboardControlModePubSubTypes.h"
#include "px4_msgs/msg/VehicleCommandPubSubTypes.h"
#include "px4_msgs/msg/VehicleOdometryPubSubTypes.h"
#include "px4_msgs/msg/VehicleStatusPubSubTypes.h"

namespace {

namespace msg = px4_msgs::msg::dds_;
using Bytes = std::vector<std::uint8_t>;

/// The independent XCDR1 little-endian writer of the golden bytes.
class GoldenCdr {
 public:
  GoldenCdr() : bytes_{0x00, 0x01, 0x00, 0x00} {}

  template <class T>
  GoldenCdr& put(T value) {
    static_assert(std::is_arithmetic_v<T>);
    while ((bytes_.size() - kHeader) % sizeof(T) != 0) bytes_.push_back(0x00);
    std::uint8_t raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));  // the host is little-endian (checked below)
    bytes_.insert(bytes_.end(), raw, raw + sizeof(T));
    return *this;
  }
  template <class T, std::size_t N>
  GoldenCdr& put(const std::array<T, N>& values) {
    for (const T v : values) put(v);
    return *this;
  }
  const Bytes& bytes() const { return bytes_; }

 private:
  static constexpr std::size_t kHeader = 4;
  Bytes bytes_;
};

template <class PubSubType>
Bytes serialize(typename PubSubType::type& message) {
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  EXPECT_TRUE(type.serialize(&message, &payload));
  return Bytes(payload.data, payload.data + payload.length);
}

template <class PubSubType>
typename PubSubType::type deserialize(const Bytes& bytes) {
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  std::memcpy(payload.data, bytes.data(), bytes.size());
  payload.length = static_cast<std::uint32_t>(bytes.size());
  typename PubSubType::type out;
  EXPECT_TRUE(type.deserialize(&payload, &out));
  return out;
}

TEST(DdsCdrGolden, HostIsLittleEndianAsTheGoldenWriterAssumes) {
  const std::uint16_t one = 1;
  std::uint8_t first = 0;
  std::memcpy(&first, &one, 1);
  ASSERT_EQ(first, 1);
}

TEST(DdsCdrGolden, OffboardControlModeLiteralBytes) {
  msg::OffboardControlMode_ m;
  m.timestamp(0x0102030405060708ull);
  m.position(false);
  m.velocity(true);
  m.acceleration(false);
  m.attitude(false);
  m.body_rate(true);
  m.thrust_and_torque(false);
  m.direct_actuator(true);
  // 4 header + 8 timestamp + 7 booleans = 19 bytes, written out by hand
  const Bytes golden = {0x00, 0x01, 0x00, 0x00, 0x08, 0x07, 0x06, 0x05, 0x04, 0x03,
                        0x02, 0x01, 0x00, 0x01, 0x00, 0x00, 0x01, 0x00, 0x01};
  EXPECT_EQ(serialize<msg::OffboardControlMode_PubSubType>(m), golden);
  EXPECT_EQ(deserialize<msg::OffboardControlMode_PubSubType>(golden), m);
}

TEST(DdsCdrGolden, ActuatorMotors) {
  msg::ActuatorMotors_ m;
  m.timestamp(1'000'000'123ull);
  m.timestamp_sample(999'999'000ull);
  m.reversible_flags(0x0a0b);
  std::array<float, 12> control{};
  for (std::size_t i = 0; i < control.size(); ++i)
    control[i] = 0.05f * static_cast<float>(i) - 0.1f;
  m.control(control);

  GoldenCdr cdr;
  cdr.put(m.timestamp()).put(m.timestamp_sample()).put(m.reversible_flags()).put(control);
  // 4 + 8 + 8 + 2 + 2 padding (float aligns to 4) + 12 x 4 = 72
  ASSERT_EQ(cdr.bytes().size(), 72u);
  EXPECT_EQ(cdr.bytes()[22], 0x00);  // the padding
  EXPECT_EQ(cdr.bytes()[23], 0x00);
  EXPECT_EQ(serialize<msg::ActuatorMotors_PubSubType>(m), cdr.bytes());
  EXPECT_EQ(deserialize<msg::ActuatorMotors_PubSubType>(cdr.bytes()), m);
}

TEST(DdsCdrGolden, VehicleOdometry) {
  msg::VehicleOdometry_ m;
  m.timestamp(123456789ull);
  m.timestamp_sample(123450000ull);
  m.pose_frame(1);
  m.position({1.5f, -2.25f, -1.0f});
  m.q({0.7071068f, 0.0f, 0.0f, 0.7071068f});
  m.velocity_frame(1);
  m.velocity({0.1f, 0.2f, -0.3f});
  m.angular_velocity({0.01f, -0.02f, 0.03f});
  m.position_variance({1e-4f, 2e-4f, 3e-4f});
  m.orientation_variance({1e-5f, 2e-5f, 3e-5f});
  m.velocity_variance({1e-3f, 2e-3f, 3e-3f});
  m.reset_counter(7);
  m.quality(-1);

  GoldenCdr cdr;
  cdr.put(m.timestamp()).put(m.timestamp_sample()).put(m.pose_frame()).put(m.position());
  cdr.put(m.q()).put(m.velocity_frame()).put(m.velocity()).put(m.angular_velocity());
  cdr.put(m.position_variance()).put(m.orientation_variance()).put(m.velocity_variance());
  cdr.put(m.reset_counter()).put(static_cast<std::int8_t>(m.quality()));
  // 4 + 8 + 8 + 1 + 3 pad + 12 + 16 + 1 + 3 pad + 5 x 12 + 1 + 1 = 118
  ASSERT_EQ(cdr.bytes().size(), 118u);
  EXPECT_EQ(cdr.bytes()[116], 7);
  EXPECT_EQ(cdr.bytes()[117], 0xff);  // int8 -1
  EXPECT_EQ(serialize<msg::VehicleOdometry_PubSubType>(m), cdr.bytes());
  EXPECT_EQ(deserialize<msg::VehicleOdometry_PubSubType>(cdr.bytes()), m);
}

TEST(DdsCdrGolden, VehicleCommand) {
  msg::VehicleCommand_ m;
  m.timestamp(42ull);
  m.param1(1.0f);
  m.param2(6.0f);
  m.param3(-3.5f);
  m.param4(4.25f);
  m.param5(47.397742);
  m.param6(8.545594);
  m.param7(488.0f);
  m.command(176);
  m.target_system(1);
  m.target_component(1);
  m.source_system(255);
  m.source_component(0x0190);
  m.confirmation(2);
  m.from_external(true);

  GoldenCdr cdr;
  cdr.put(m.timestamp()).put(m.param1()).put(m.param2()).put(m.param3()).put(m.param4());
  cdr.put(m.param5()).put(m.param6()).put(m.param7()).put(m.command());
  cdr.put(m.target_system()).put(m.target_component()).put(m.source_system());
  cdr.put(m.source_component()).put(m.confirmation()).put(static_cast<std::uint8_t>(1));
  // 4 + 8 + 4 x 4 + 2 x 8 (at 24, aligned) + 4 + 4 + 3 + 1 pad + 2 + 1 + 1 = 60
  ASSERT_EQ(cdr.bytes().size(), 60u);
  EXPECT_EQ(cdr.bytes()[4 + 51], 0x00);  // padding before the uint16
  EXPECT_EQ(serialize<msg::VehicleCommand_PubSubType>(m), cdr.bytes());
  EXPECT_EQ(deserialize<msg::VehicleCommand_PubSubType>(cdr.bytes()), m);
}

TEST(DdsCdrGolden, VehicleStatus) {
  msg::VehicleStatus_ m;
  m.timestamp(1000);
  m.armed_time(2000);
  m.takeoff_time(3000);
  m.arming_state(2);
  m.latest_arming_reason(4);
  m.latest_disarming_reason(9);
  m.nav_state_timestamp(4000);
  m.nav_state_user_intention(14);
  m.nav_state(14);
  m.executor_in_charge(0);
  m.valid_nav_states_mask(0x7fffffffu);
  m.can_set_nav_states_mask(0x00004fffu);
  m.failure_detector_status(0x0081);
  m.hil_state(0);
  m.vehicle_type(1);
  m.failsafe(false);
  m.failsafe_and_user_took_over(false);
  m.failsafe_defer_state(1);
  m.gcs_connection_lost(true);
  m.gcs_connection_lost_counter(3);
  m.system_type(13);
  m.system_id(1);
  m.component_id(1);
  m.safety_off(true);
  m.power_input_valid(true);
  m.pre_flight_checks_pass(true);

  GoldenCdr cdr;
  cdr.put(m.timestamp()).put(m.armed_time()).put(m.takeoff_time());
  cdr.put(m.arming_state()).put(m.latest_arming_reason()).put(m.latest_disarming_reason());
  cdr.put(m.nav_state_timestamp());
  cdr.put(m.nav_state_user_intention()).put(m.nav_state()).put(m.executor_in_charge());
  cdr.put(m.valid_nav_states_mask()).put(m.can_set_nav_states_mask());
  cdr.put(m.failure_detector_status()).put(m.hil_state()).put(m.vehicle_type());
  const auto b = [](bool v) { return static_cast<std::uint8_t>(v ? 1 : 0); };
  cdr.put(b(m.failsafe())).put(b(m.failsafe_and_user_took_over())).put(m.failsafe_defer_state());
  cdr.put(b(m.gcs_connection_lost())).put(m.gcs_connection_lost_counter());
  cdr.put(b(m.high_latency_data_link_lost()));
  cdr.put(b(m.is_vtol())).put(b(m.is_vtol_tailsitter())).put(b(m.in_transition_mode()));
  cdr.put(b(m.in_transition_to_fw()));
  cdr.put(m.system_type()).put(m.system_id()).put(m.component_id());
  cdr.put(b(m.safety_button_available())).put(b(m.safety_off()));
  cdr.put(b(m.power_input_valid())).put(b(m.usb_connected()));
  cdr.put(b(m.open_drone_id_system_present())).put(b(m.open_drone_id_system_healthy()));
  cdr.put(b(m.parachute_system_present())).put(b(m.parachute_system_healthy()));
  cdr.put(b(m.avoidance_system_required())).put(b(m.avoidance_system_valid()));
  cdr.put(b(m.rc_calibration_in_progress())).put(b(m.calibration_enabled()));
  cdr.put(b(m.pre_flight_checks_pass()));
  // 4 + 3 x 8 + 3 + 5 pad + 8 (at 32) + 3 + 1 pad + 2 x 4 (at 44) + 2 (at 52) + 2 + 26 x 1 = 86
  ASSERT_EQ(cdr.bytes().size(), 86u);
  EXPECT_EQ(serialize<msg::VehicleStatus_PubSubType>(m), cdr.bytes());
  EXPECT_EQ(deserialize<msg::VehicleStatus_PubSubType>(cdr.bytes()), m);
}

TEST(DdsCdrGolden, TypeNamesAreRos2s) {
  EXPECT_STREQ(msg::VehicleOdometry_PubSubType().getName(),
               "px4_msgs::msg::dds_::VehicleOdometry_");
  EXPECT_STREQ(msg::ActuatorMotors_PubSubType().getName(), "px4_msgs::msg::dds_::ActuatorMotors_");
  EXPECT_STREQ(msg::VehicleStatus_PubSubType().getName(), "px4_msgs::msg::dds_::VehicleStatus_");
}

}  // namespace
