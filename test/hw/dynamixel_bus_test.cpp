// DynamixelBus against a scripted transport: a late reply to an earlier request, arriving after
// the bus dropped stale input, is not taken for the reply to the next read.
#include "aerobull/hw/dynamixel_bus.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <deque>
#include <string>
#include <utility>
#include <vector>

#include "aerobull/hw/dynamixel_error.hpp"
#include "aerobull/hw/dynamixel_protocol2.hpp"
#include "aerobull/hw/transport.hpp"

namespace aerobull::hw {
namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes bytesOf(const protocol2::Packet& p) { return Bytes(p.data(), p.data() + p.size()); }

// Each write is answered with the next scripted bytes; discardInput() drops what is unread.
class ScriptedTransport final : public Transport {
 public:
  explicit ScriptedTransport(std::deque<Bytes> answers) : answers_(std::move(answers)) {}
  void write(const std::uint8_t*, std::size_t) override {
    ++writes;
    if (answers_.empty()) return;
    rx_.insert(rx_.end(), answers_.front().begin(), answers_.front().end());
    answers_.pop_front();
  }
  std::size_t read(std::uint8_t* data, std::size_t size, double) override {
    const std::size_t n = std::min(size, rx_.size());
    std::copy(rx_.begin(), rx_.begin() + static_cast<long>(n), data);
    rx_.erase(rx_.begin(), rx_.begin() + static_cast<long>(n));
    return n;
  }
  void discardInput() override { rx_.clear(); }
  const std::string& name() const override { return name_; }
  int writes = 0;

 private:
  std::deque<Bytes> answers_;
  Bytes rx_;
  std::string name_ = "scripted";
};

constexpr std::uint8_t kId = 2;
const std::uint8_t kValue[1] = {0x2a};

// a timed-out write's status (no data), arriving just before the read's own reply
Bytes lateWriteStatusThenReadReply() {
  Bytes b = bytesOf(protocol2::encodeStatus(kId, 0, nullptr, 0));
  const Bytes reply = bytesOf(protocol2::encodeStatus(kId, 0, kValue, 1));
  b.insert(b.end(), reply.begin(), reply.end());
  return b;
}

TEST(DynamixelBus, ALateReplyOfAnotherSizeIsRetriedNotTakenForTheRead) {
  ScriptedTransport port(
      {lateWriteStatusThenReadReply(), bytesOf(protocol2::encodeStatus(kId, 0, kValue, 1))});
  Protocol2Bus bus(port, DynamixelBusParams{});
  const auto status = bus.read(kId, 68, 1, /*retries=*/1);
  ASSERT_EQ(status.params.size(), 1u);
  EXPECT_EQ(status.params.data()[0], 0x2a);
  EXPECT_EQ(port.writes, 2);  // sent again after the stale reply
}

TEST(DynamixelBus, ALateReplyWithoutRetriesLeftIsOneLineNamingIt) {
  ScriptedTransport port({lateWriteStatusThenReadReply()});
  Protocol2Bus bus(port, DynamixelBusParams{});
  try {
    bus.read(kId, 68, 1, /*retries=*/0);
    FAIL() << "no error";
  } catch (const PacketError& e) {
    EXPECT_EQ(e.fault(), PacketFault::kUnexpectedReply);
    EXPECT_EQ(std::string(e.what()),
              "protocol 2.0 read to ID 2 on scripted: reply carries 0 data bytes, expected 1 "
              "(a late reply to an earlier request)");
  }
}

TEST(DynamixelBus, ARefusedReadIsReturnedForTheCallerToJudge) {
  // a device error (here: data range error 0x04) comes without data and is not a late reply
  ScriptedTransport port({bytesOf(protocol2::encodeStatus(kId, 0x04, nullptr, 0))});
  Protocol2Bus bus(port, DynamixelBusParams{});
  const auto status = bus.read(kId, 68, 1, /*retries=*/1);
  EXPECT_EQ(status.error, 0x04);
  EXPECT_EQ(port.writes, 1);
}

}  // namespace
}  // namespace aerobull::hw
