#include "aerobull/scenarios/multi_message_error.hpp"

#include <utility>

namespace aerobull::scenarios {
namespace {

std::string joinLines(const std::vector<std::string>& messages) {
  std::string all;
  for (const auto& m : messages) all += (all.empty() ? "" : "\n") + m;
  return all;
}

}  // namespace

MultiMessageError::MultiMessageError(std::vector<std::string> messages)
    : std::runtime_error(joinLines(messages)), messages_(std::move(messages)) {}

}  // namespace aerobull::scenarios
