// A Dynamixel bus master: one request, one status reply, over a Transport, with a reply
// timeout and retries. The codecs (dynamixel_protocol1/2.hpp) build and parse the bytes; this
// layer only moves them and turns silence and garbage into clear errors.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>

#include "aerobull/hw/byte_buffer.hpp"
#include "aerobull/hw/dynamixel_error.hpp"
#include "aerobull/hw/dynamixel_protocol1.hpp"
#include "aerobull/hw/dynamixel_protocol2.hpp"
#include "aerobull/hw/transport.hpp"

namespace aerobull::hw {

struct DynamixelBusParams {
  /// Longest wait for a status packet [s]. Assumed 2 ms: a reply at 1 Mbit/s is ~0.1 ms on the
  /// wire plus the servo's Return Delay Time (set to 0 by the drivers) and up to 1 ms of USB
  /// latency in the U2D2's low-latency mode; 2 ms keeps one missed reply inside half of the
  /// 4 ms control cycle.
  double reply_timeout_s = 0.002;
};

/// Protocol 1.0 for DynamixelBus.
struct Protocol1Codec {
  using Address = std::uint8_t;
  using Packet = protocol1::Packet;
  using StatusPacket = protocol1::StatusPacket;
  using SyncWriteItem = protocol1::SyncWriteItem;
  static constexpr const char* kName = "protocol 1.0";
  static constexpr std::uint8_t kBroadcastId = protocol1::kBroadcastId;
};

/// Protocol 2.0 for DynamixelBus.
struct Protocol2Codec {
  using Address = std::uint16_t;
  using Packet = protocol2::Packet;
  using StatusPacket = protocol2::StatusPacket;
  using SyncWriteItem = protocol2::SyncWriteItem;
  static constexpr const char* kName = "protocol 2.0";
  static constexpr std::uint8_t kBroadcastId = protocol2::kBroadcastId;
};

/// Request/reply over one transport. Not thread-safe: one bus per thread (the control loop).
/// Every method that waits for a reply throws NoReplyError when none arrives in time, and
/// PacketError when the reply is corrupt or comes from another ID, after retries further
/// attempts (each preceded by dropping stale input). Device error bits are not thrown: they are
/// in the returned status for the caller to judge (a warning bit still carries valid data).
template <class Codec>
class DynamixelBus {
 public:
  using Address = typename Codec::Address;
  using StatusPacket = typename Codec::StatusPacket;
  using SyncWriteItem = typename Codec::SyncWriteItem;

  DynamixelBus(Transport& transport, const DynamixelBusParams& params);

  StatusPacket ping(std::uint8_t id, int retries);
  /// READ length bytes at address; the data are status.params.
  StatusPacket read(std::uint8_t id, Address address, Address length, int retries);
  /// WRITE; waits for and returns the status only when expect_reply (the device's Status
  /// Return Level decides whether it answers writes). Throws std::invalid_argument when a
  /// reply is expected from the broadcast ID.
  std::optional<StatusPacket> write(std::uint8_t id, Address address, const std::uint8_t* data,
                                    std::size_t size, bool expect_reply, int retries);
  /// SYNC WRITE to several devices; never answered.
  void syncWrite(Address address, Address data_length, const SyncWriteItem* items,
                 std::size_t count);

  Transport& transport() { return transport_; }
  const DynamixelBusParams& params() const { return params_; }

 private:
  // expected_params: the data bytes an error-free reply must carry (a read's length), or
  // kAnyParams
  static constexpr std::size_t kAnyParams = static_cast<std::size_t>(-1);
  StatusPacket exchange(const typename Codec::Packet& request, std::uint8_t id, int retries,
                        const char* what, std::size_t expected_params = kAnyParams);
  StatusPacket receive(std::uint8_t id, const char* what);

  Transport& transport_;
  DynamixelBusParams params_;
  ByteBuffer<2 * Codec::Packet::kCapacity> rx_;
};

using Protocol1Bus = DynamixelBus<Protocol1Codec>;
using Protocol2Bus = DynamixelBus<Protocol2Codec>;

}  // namespace aerobull::hw
