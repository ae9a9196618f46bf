// The one shape of error the command line reports line by line: a list of messages, each one
// problem (a YAML field, a Slurm task, a shard file), what() joining them with newlines.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace aerobull::scenarios {

class MultiMessageError : public std::runtime_error {
 public:
  /// Messages shown at most: a file with hundreds of problems shows the first ones and how many
  /// more there are, "... and N more errors", as the last message.
  static constexpr std::size_t kMaxShown = 20;

  explicit MultiMessageError(std::vector<std::string> messages);
  /// The first kMaxShown messages, then the "... and N more errors" line when there are more.
  const std::vector<std::string>& messages() const { return messages_; }

 private:
  std::vector<std::string> messages_;
};

/// Every validation message of a scenario or grid file, "file:line: field: what (allowed:
/// ...)" each.
class ScenarioError : public MultiMessageError {
 public:
  using MultiMessageError::MultiMessageError;
};

}  // namespace aerobull::scenarios
