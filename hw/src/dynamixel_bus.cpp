#include "aerobull/hw/dynamixel_bus.hpp"

#include <cstdio>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "aerobull/hw/monotonic_clock.hpp"

namespace aerobull::hw {
namespace {

template <class Codec>
std::size_t codecFindHeader(const std::uint8_t* data, std::size_t size) {
  if constexpr (std::is_same_v<Codec, Protocol1Codec>) {
    return protocol1::findHeader(data, size);
  } else {
    return protocol2::findHeader(data, size);
  }
}

template <class Codec>
std::optional<std::size_t> codecPacketSize(const std::uint8_t* data, std::size_t size) {
  if constexpr (std::is_same_v<Codec, Protocol1Codec>) {
    return protocol1::packetSize(data, size);
  } else {
    return protocol2::packetSize(data, size);
  }
}

template <class Codec>
typename Codec::StatusPacket codecDecodeStatus(const std::uint8_t* data, std::size_t size) {
  if constexpr (std::is_same_v<Codec, Protocol1Codec>) {
    return protocol1::decodeStatus(data, size);
  } else {
    return protocol2::decodeStatus(data, size);
  }
}

std::string milliseconds(double seconds) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.1f ms", seconds * 1e3);
  return text;
}

}  // namespace

template <class Codec>
DynamixelBus<Codec>::DynamixelBus(Transport& transport, const DynamixelBusParams& params)
    : transport_(transport), params_(params) {
  if (!(params.reply_timeout_s > 0.0)) {
    throw std::invalid_argument(std::string(Codec::kName) + " bus on " + transport.name() +
                                ": reply_timeout_s must be > 0");
  }
}

template <class Codec>
typename DynamixelBus<Codec>::StatusPacket DynamixelBus<Codec>::ping(std::uint8_t id, int retries) {
  if constexpr (std::is_same_v<Codec, Protocol1Codec>) {
    return exchange(protocol1::encodePing(id), id, retries, "ping");
  } else {
    return exchange(protocol2::encodePing(id), id, retries, "ping");
  }
}

template <class Codec>
typename DynamixelBus<Codec>::StatusPacket DynamixelBus<Codec>::read(std::uint8_t id,
                                                                     Address address,
                                                                     Address length, int retries) {
  if constexpr (std::is_same_v<Codec, Protocol1Codec>) {
    return exchange(protocol1::encodeRead(id, address, length), id, retries, "read", length);
  } else {
    return exchange(protocol2::encodeRead(id, address, length), id, retries, "read", length);
  }
}

template <class Codec>
std::optional<typename DynamixelBus<Codec>::StatusPacket> DynamixelBus<Codec>::write(
    std::uint8_t id, Address address, const std::uint8_t* data, std::size_t size, bool expect_reply,
    int retries) {
  if (expect_reply && id == Codec::kBroadcastId) {
    throw std::invalid_argument(std::string(Codec::kName) +
                                " write: the broadcast ID never answers a write");
  }
  const auto packet = [&] {
    if constexpr (std::is_same_v<Codec, Protocol1Codec>) {
      return protocol1::encodeWrite(id, address, data, size);
    } else {
      return protocol2::encodeWrite(id, address, data, size);
    }
  }();
  if (!expect_reply) {
    transport_.write(packet.data(), packet.size());
    return std::nullopt;
  }
  return exchange(packet, id, retries, "write");
}

template <class Codec>
void DynamixelBus<Codec>::syncWrite(Address address, Address data_length,
                                    const SyncWriteItem* items, std::size_t count) {
  if constexpr (std::is_same_v<Codec, Protocol1Codec>) {
    const auto packet = protocol1::encodeSyncWrite(address, data_length, items, count);
    transport_.write(packet.data(), packet.size());
  } else {
    const auto packet = protocol2::encodeSyncWrite(address, data_length, items, count);
    transport_.write(packet.data(), packet.size());
  }
}

template <class Codec>
typename DynamixelBus<Codec>::StatusPacket DynamixelBus<Codec>::exchange(
    const typename Codec::Packet& request, std::uint8_t id, int retries, const char* what,
    std::size_t expected_params) {
  if (id == Codec::kBroadcastId) {
    throw std::invalid_argument(std::string(Codec::kName) + " " + what +
                                ": a single reply cannot be awaited from the broadcast ID");
  }
  for (int attempt = 0;; ++attempt) {
    try {
      // a late reply to an earlier, timed-out request would otherwise be taken for this one
      transport_.discardInput();
      transport_.write(request.data(), request.size());
      StatusPacket status = receive(id, what);
      // the late reply can also come after the discard: a timed-out write's status (no data)
      // then answers this read (seen in the SITL tests on a loaded host). An error-free reply to
      // a read carries exactly its length, so another size is retried like a corrupt reply.
      if (expected_params != kAnyParams && status.error == 0 &&
          status.params.size() != expected_params) {
        throw PacketError(PacketFault::kUnexpectedReply,
                          std::string(Codec::kName) + " " + what + " to ID " + std::to_string(id) +
                              " on " + transport_.name() + ": reply carries " +
                              std::to_string(status.params.size()) + " data bytes, expected " +
                              std::to_string(expected_params) +
                              " (a late reply to an earlier request)");
      }
      return status;
    } catch (const DynamixelError&) {
      if (attempt >= retries) throw;
    }
  }
}

template <class Codec>
typename DynamixelBus<Codec>::StatusPacket DynamixelBus<Codec>::receive(std::uint8_t id,
                                                                        const char* what) {
  rx_.clear();
  const double deadline_s = monotonicNow_s() + params_.reply_timeout_s;
  std::uint8_t chunk[Codec::Packet::kCapacity];
  for (;;) {
    // drop noise before a header; a header that cannot start a packet loses its first byte
    rx_.eraseFront(codecFindHeader<Codec>(rx_.data(), rx_.size()));
    std::optional<std::size_t> size;
    try {
      size = codecPacketSize<Codec>(rx_.data(), rx_.size());
    } catch (const PacketError& error) {
      if (error.fault() == PacketFault::kOversized) throw;
      rx_.eraseFront(1);
      continue;
    }
    if (size && rx_.size() >= *size) {
      StatusPacket status = codecDecodeStatus<Codec>(rx_.data(), *size);
      if (status.id != id) {
        throw PacketError(PacketFault::kUnexpectedReply,
                          std::string(Codec::kName) + " " + what + " to ID " + std::to_string(id) +
                              " on " + transport_.name() + ": reply came from ID " +
                              std::to_string(status.id));
      }
      return status;
    }
    const double remaining_s = deadline_s - monotonicNow_s();
    if (remaining_s <= 0.0) {
      const std::string where = std::string(Codec::kName) + " " + what + " to ID " +
                                std::to_string(id) + " on " + transport_.name();
      if (!rx_.empty()) {
        throw PacketError(PacketFault::kTruncated,
                          where + ": reply truncated, " + std::to_string(rx_.size()) +
                              " bytes within " + milliseconds(params_.reply_timeout_s));
      }
      throw NoReplyError(id, where + ": no reply within " + milliseconds(params_.reply_timeout_s));
    }
    const std::size_t room = rx_.capacity() - rx_.size();
    const std::size_t want = size ? *size - rx_.size() : Codec::Packet::kCapacity;
    const std::size_t n = transport_.read(chunk, want < room ? want : room, remaining_s);
    rx_.append(chunk, n);
  }
}

template class DynamixelBus<Protocol1Codec>;
template class DynamixelBus<Protocol2Codec>;

}  // namespace aerobull::hw
