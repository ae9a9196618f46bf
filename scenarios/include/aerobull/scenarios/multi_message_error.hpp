// The one shape of error the command line reports line by line: a list of messages, each one
// problem (a YAML field, a Slurm task, a shard file), what() joining them with newlines.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace aerobull::scenarios {

class MultiMessageError : public std::runtime_error {
 public:
  explicit MultiMessageError(std::vector<std::string> messages);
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
