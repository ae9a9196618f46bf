#include "aerobull/scenarios/multi_message_error.hpp"

#include <algorithm>
#include <utility>

namespace aerobull::scenarios {
namespace {

std::string joinLines(const std::vector<std::string>& messages) {
  std::string all;
  for (const auto& m : messages) all += (all.empty() ? "" : "\n") + m;
  return all;
}

std::vector<std::string> firstShown(std::vector<std::string> messages) {
  const std::size_t more =
      messages.size() - std::min(messages.size(), MultiMessageError::kMaxShown);
  if (more > 0) {
    messages.resize(MultiMessageError::kMaxShown);
    messages.push_back("... and " + std::to_string(more) + " more error" + (more > 1 ? "s" : ""));
  }
  return messages;
}

}  // namespace

// the base is built first, from a copy; the member then takes the moved list
MultiMessageError::MultiMessageError(std::vector<std::string> messages)
    : std::runtime_error(joinLines(firstShown(messages))),
      messages_(firstShown(std::move(messages))) {}

}  // namespace aerobull::scenarios
