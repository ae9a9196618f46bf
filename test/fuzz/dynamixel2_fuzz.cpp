// Fuzz target: the Dynamixel protocol 2.0 codec on arbitrary bytes (dynamixel_stream.hpp says
// what is checked). A PacketError is the codec's answer to bad bytes; anything else is a finding.
#include "dynamixel_stream.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  aerobull::fuzz::checkDynamixelBytes<aerobull::hw::Protocol2>(data, size);
  return 0;
}
