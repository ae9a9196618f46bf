// Fuzz target: the Dynamixel protocol 2.0 codec on arbitrary bytes (dynamixel_stream.hpp says
// what is checked). A PacketError is the codec's answer to bad bytes; anything else is a finding.
#include "aerobull/hw/dynamixel_protocol2.hpp"
#include "dynamixel_stream.hpp"
#include "fuzz_input.hpp"

namespace {

struct Protocol {
  static constexpr std::size_t kHeaderSize = aerobull::hw::protocol2::kHeaderSize;
  template <class... A>
  static auto decodeInstruction(A... a) {
    return aerobull::hw::protocol2::decodeInstruction(a...);
  }
  template <class... A>
  static auto decodeStatus(A... a) {
    return aerobull::hw::protocol2::decodeStatus(a...);
  }
  template <class... A>
  static auto encodeInstruction(A... a) {
    return aerobull::hw::protocol2::encodeInstruction(a...);
  }
  template <class... A>
  static auto encodeStatus(A... a) {
    return aerobull::hw::protocol2::encodeStatus(a...);
  }
  template <class... A>
  static auto findHeader(A... a) {
    return aerobull::hw::protocol2::findHeader(a...);
  }
  template <class... A>
  static auto packetSize(A... a) {
    return aerobull::hw::protocol2::packetSize(a...);
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  aerobull::fuzz::checkDynamixelBytes<Protocol>(data, size);
  return 0;
}
