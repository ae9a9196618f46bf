// A serial byte stream cut into Dynamixel packets, written once for both protocols: the servo
// emulators' receive loop (ax12a_emulator.cpp, xl430_emulator.cpp) and the Dynamixel fuzz
// targets (test/fuzz/dynamixel_stream.hpp) share it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>

#include "aerobull/hw/byte_buffer.hpp"
#include "aerobull/hw/dynamixel_error.hpp"
#include "aerobull/hw/dynamixel_protocol1.hpp"
#include "aerobull/hw/dynamixel_protocol2.hpp"

namespace aerobull::hw {

/// The protocol 1.0 and 2.0 codecs as types, for code templated on the protocol.
struct Protocol1 {
  static constexpr std::size_t kHeaderSize = protocol1::kHeaderSize;
  static constexpr auto findHeader = &protocol1::findHeader;
  static constexpr auto packetSize = &protocol1::packetSize;
  static constexpr auto decodeInstruction = &protocol1::decodeInstruction;
  static constexpr auto decodeStatus = &protocol1::decodeStatus;
  static constexpr auto encodeInstruction = &protocol1::encodeInstruction;
  static constexpr auto encodeStatus = &protocol1::encodeStatus;
};
struct Protocol2 {
  static constexpr std::size_t kHeaderSize = protocol2::kHeaderSize;
  static constexpr auto findHeader = &protocol2::findHeader;
  static constexpr auto packetSize = &protocol2::packetSize;
  static constexpr auto decodeInstruction = &protocol2::decodeInstruction;
  static constexpr auto decodeStatus = &protocol2::decodeStatus;
  static constexpr auto encodeInstruction = &protocol2::encodeInstruction;
  static constexpr auto encodeStatus = &protocol2::encodeStatus;
};

/// Hands every complete packet at the front of `rx` to on_packet(data, size) and removes it:
/// bytes before a header are dropped, and so is the first byte of a header whose length field
/// cannot be (the next header may start inside it). Returns with an incomplete packet, if any,
/// left at the front of `rx` for the next bytes.
template <class P, std::size_t N, class OnPacket>
void takePackets(ByteBuffer<N>& rx, OnPacket&& on_packet) {
  for (;;) {
    rx.eraseFront(P::findHeader(rx.data(), rx.size()));
    std::optional<std::size_t> size;
    try {
      size = P::packetSize(rx.data(), rx.size());
    } catch (const PacketError&) {
      rx.eraseFront(1);
      continue;
    }
    if (!size || rx.size() < *size) return;
    on_packet(rx.data(), *size);
    rx.eraseFront(*size);
  }
}

}  // namespace aerobull::hw
