// Output files built in a hidden folder beside the output folder and moved into it only once
// all of them are complete, so that an interrupted or killed command leaves the output folder
// as it was: `run` (timeseries, summary, plots) and the final files of `sweep`.
#pragma once

#include <string>

namespace aerobull::app {

class StagedOutput {
 public:
  /// Creates PARENT/.NAME.partial-PID beside `out_dir` (and PARENT), removing the stages that
  /// killed earlier commands left there (their process is gone).
  /// @throws std::runtime_error naming `out_dir` when the folder cannot be created.
  explicit StagedOutput(const std::string& out_dir);
  /// Removes the stage and what it holds unless publish() has moved it into place or keep().
  ~StagedOutput();
  StagedOutput(const StagedOutput&) = delete;
  StagedOutput& operator=(const StagedOutput&) = delete;

  /// Where to write the files.
  const std::string& dir() const { return stage_; }

  /// Moves the files into `out_dir`: when it is absent or empty, in one rename of the whole
  /// folder; else file by file, each one rename (a file of the same name is replaced).
  /// @throws std::runtime_error naming the file that could not be moved.
  void publish();
  /// Leaves the stage in place after a failure: the log an error message names (a gnuplot
  /// failure's) stays readable. The next StagedOutput of the same folder removes it.
  void keep() { kept_ = true; }

 private:
  std::string out_, stage_;
  bool published_ = false;
  bool kept_ = false;
};

}  // namespace aerobull::app
