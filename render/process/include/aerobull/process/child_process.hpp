// Running an external program (ffmpeg, gnuplot, sbatch, squeue, scontrol, ffprobe in tests):
// from an argument vector, never through a shell, so file names need no quoting and cannot
// inject commands. The one place in the project that starts a child process.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <stdexcept>
#include <string>
#include <vector>

namespace aerobull::process {

/// runProgram()'s status when the program could not be started (not on PATH, not executable),
/// as a shell reports it.
inline constexpr int kProgramNotFound = 127;

/// A child that could not be started; what() names the program and the reason.
class ProcessError : public std::runtime_error {
 public:
  ProcessError(const std::string& message, bool not_found)
      : std::runtime_error(message), not_found_(not_found) {}
  /// The program is not on PATH (or not executable), as opposed to e.g. out of processes.
  bool notFound() const { return not_found_; }

 private:
  bool not_found_;
};

/// Where the child's standard streams go. Nothing else is inherited: every other descriptor is
/// closed in the child, its signal mask is empty and SIGPIPE has its default action.
struct Redirects {
  /// stdin from a pipe whose write end the parent holds (ChildProcess::stdinFd), else
  /// /dev/null.
  bool stdin_pipe = false;
  /// stdout into a pipe the parent reads (ChildProcess::readOutput); stderr then goes to the
  /// output below.
  bool capture_stdout = false;
  /// stdout (unless captured) and stderr: this open descriptor when >= 0, else the file
  /// output_path (created or truncated), else /dev/null.
  int output_fd = -1;
  std::string output_path;
};

/// One running program. Destroying it while the program still runs kills (SIGKILL) and reaps
/// it, so no child outlives its owner by accident.
class ChildProcess {
 public:
  /// Starts argv[0], looked up on PATH as a shell would (posix_spawnp).
  /// @throws ProcessError when argv is empty or the program cannot be started; a program not
  /// on PATH is named with the PATH searched.
  explicit ChildProcess(std::vector<std::string> argv, const Redirects& redirects = {});
  ~ChildProcess();

  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ChildProcess(ChildProcess&&) = delete;
  ChildProcess& operator=(ChildProcess&&) = delete;

  pid_t pid() const { return pid_; }
  const std::vector<std::string>& arguments() const { return argv_; }

  /// Write end of the child's stdin (Redirects::stdin_pipe), -1 otherwise or once closed.
  int stdinFd() const { return stdin_fd_; }
  /// Closes the child's stdin: end of input.
  void closeStdin();
  /// Reads the captured stdout (Redirects::capture_stdout) until the child closes it.
  std::string readOutput();

  /// Waits up to `timeout` for the child to end; true when it has (see exitCode).
  bool waitFor(std::chrono::milliseconds timeout);
  /// Waits for the child to end and returns exitCode().
  int wait();
  /// SIGKILL and reap, unless it has already been reaped.
  void kill();

  bool reaped() const { return reaped_; }
  /// Exit status, or 128 + signal when a signal ended it (valid once reaped).
  int exitCode() const;
  /// "exited with status 1", "was killed by signal 9 (Killed)" (valid once reaped).
  std::string describeExit() const;

 private:
  void closeFd(int& fd);

  std::vector<std::string> argv_;
  pid_t pid_ = -1;
  bool reaped_ = false;
  int status_ = 0;  // waitpid status
  int stdin_fd_ = -1;
  int stdout_fd_ = -1;
};

/// Runs argv[0] (looked up on PATH) with `argv`, stdin from /dev/null, waits for it and returns
/// its exit status (128 + signal when a signal ended it, kProgramNotFound when it did not
/// start). stdout and stderr both go to `output_path` (truncated), or are discarded when it is
/// empty: callers read the file to explain a failure or to parse the answer.
/// @throws ProcessError when it cannot start for another reason (output file not writable,
/// no processes left).
int runProgram(const std::vector<std::string>& argv, const std::string& output_path = "");

}  // namespace aerobull::process
