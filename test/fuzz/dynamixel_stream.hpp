// The Dynamixel fuzz targets' checks, one template for both protocols: the bytes decoded as one
// instruction and as one status packet (a packet that decodes must encode back to the same
// bytes: the codecs agree on stuffing, length and checksum), and the bytes as a serial stream
// cut into packets by the servo emulators' receive loop (hw::takePackets,
// hw/include/aerobull/hw/dynamixel_packet_stream.hpp), fed in chunks whose sizes the first byte
// picks.
#pragma once

#include <algorithm>
#include <cstdlib>
#include <optional>

#include "aerobull/hw/byte_buffer.hpp"
#include "aerobull/hw/dynamixel_error.hpp"
#include "aerobull/hw/dynamixel_packet_stream.hpp"

namespace aerobull::fuzz {

template <class Packet>
void requireSameBytes(const Packet& encoded, const std::uint8_t* data, std::size_t size) {
  if (encoded.size() != size || !std::equal(encoded.begin(), encoded.end(), data)) std::abort();
}

/// P: hw::Protocol1 or hw::Protocol2 (dynamixel_packet_stream.hpp). An encoder that
/// throws on what its decoder accepted escapes as an uncaught exception: a finding too.
template <class P>
void checkDynamixelBytes(const std::uint8_t* data, std::size_t size) {
  using hw::PacketError;
  std::optional<decltype(P::decodeInstruction(data, size))> instruction;
  try {
    instruction = P::decodeInstruction(data, size);
  } catch (const PacketError&) {
  }
  if (instruction) {
    requireSameBytes(P::encodeInstruction(instruction->id, instruction->instruction,
                                          instruction->params.data(), instruction->params.size()),
                     data, size);
  }
  std::optional<decltype(P::decodeStatus(data, size))> status;
  try {
    status = P::decodeStatus(data, size);
  } catch (const PacketError&) {
  }
  if (status) {
    requireSameBytes(
        P::encodeStatus(status->id, status->error, status->params.data(), status->params.size()),
        data, size);
  }

  hw::ByteBuffer<2048> rx;
  const std::size_t chunk = size == 0 ? 1 : 1 + data[0] % 64;
  for (std::size_t at = 0; at < size; at += chunk) {
    const std::size_t n = std::min(chunk, size - at);
    if (n > rx.capacity() - rx.size()) std::abort();  // takePackets must keep rx short
    rx.append(data + at, n);
    hw::takePackets<P>(rx, [](const std::uint8_t* packet, std::size_t packet_size) {
      if (packet_size < P::kHeaderSize) std::abort();
      try {
        P::decodeInstruction(packet, packet_size);
      } catch (const PacketError&) {
      }
    });
  }
}

}  // namespace aerobull::fuzz
