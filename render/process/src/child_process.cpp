#include "aerobull/process/child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <thread>
#include <utility>

extern char** environ;  // NOLINT: POSIX global, passed on to the child unchanged

namespace aerobull::process {

namespace {

using Clock = std::chrono::steady_clock;
constexpr std::chrono::milliseconds kPollInterval{5};

// RAII for the two posix_spawn attribute objects
struct SpawnSetup {
  posix_spawn_file_actions_t actions;
  posix_spawnattr_t attr;
  SpawnSetup() {
    posix_spawn_file_actions_init(&actions);
    posix_spawnattr_init(&attr);
  }
  ~SpawnSetup() {
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
  }
  SpawnSetup(const SpawnSetup&) = delete;
  SpawnSetup& operator=(const SpawnSetup&) = delete;
};

void closeQuietly(int fd) {
  if (fd >= 0) {
    ::close(fd);
  }
}

}  // namespace

ChildProcess::ChildProcess(std::vector<std::string> argv, const Redirects& redirects)
    : argv_(std::move(argv)) {
  if (argv_.empty() || argv_[0].empty()) {
    throw ProcessError("process: no program given", false);
  }
  std::vector<char*> args;
  args.reserve(argv_.size() + 1);
  for (std::string& a : argv_) {
    args.push_back(a.data());
  }
  args.push_back(nullptr);

  // pipes are close-on-exec on our side; the child gets its ends through dup2 only
  int in_pipe[2] = {-1, -1};
  int out_pipe[2] = {-1, -1};
  int output_file = -1;
  auto closeAll = [&] {
    for (int fd : {in_pipe[0], in_pipe[1], out_pipe[0], out_pipe[1], output_file}) {
      closeQuietly(fd);
    }
  };
  if ((redirects.stdin_pipe && ::pipe2(in_pipe, O_CLOEXEC) != 0) ||
      (redirects.capture_stdout && ::pipe2(out_pipe, O_CLOEXEC) != 0)) {
    const int error = errno;
    closeAll();
    throw ProcessError(argv_[0] + ": cannot create a pipe: " + std::strerror(error), false);
  }

  SpawnSetup setup;
  posix_spawn_file_actions_t* actions = &setup.actions;
  if (redirects.stdin_pipe) {
    posix_spawn_file_actions_adddup2(actions, in_pipe[0], STDIN_FILENO);
  } else {
    posix_spawn_file_actions_addopen(actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  }
  // the descriptor that stdout (unless captured) and stderr share
  const int shared = redirects.capture_stdout ? STDERR_FILENO : STDOUT_FILENO;
  if (redirects.output_fd >= 0) {
    posix_spawn_file_actions_adddup2(actions, redirects.output_fd, shared);
  } else if (redirects.output_path.empty()) {
    posix_spawn_file_actions_addopen(actions, shared, "/dev/null", O_WRONLY, 0);
  } else {
    // opened here, not in the child: a bad path must not look like a missing program
    output_file =
        ::open(redirects.output_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (output_file < 0) {
      const int error = errno;
      closeAll();
      throw ProcessError(argv_[0] + ": cannot open its output file " + redirects.output_path +
                             ": " + std::strerror(error),
                         false);
    }
    posix_spawn_file_actions_adddup2(actions, output_file, shared);
  }
  if (redirects.capture_stdout) {
    posix_spawn_file_actions_adddup2(actions, out_pipe[1], STDOUT_FILENO);
  } else {
    posix_spawn_file_actions_adddup2(actions, STDOUT_FILENO, STDERR_FILENO);
  }
#if defined(__GLIBC__)
#if __GLIBC_PREREQ(2, 34)
  posix_spawn_file_actions_addclosefrom_np(actions, STDERR_FILENO + 1);
#endif
#endif
  // default signal handling whatever this process has set up (e.g. SIGPIPE blocked in a
  // writer thread): a child writing into a closed pipe must die, not loop on EPIPE
  sigset_t no_signals;
  sigemptyset(&no_signals);
  posix_spawnattr_setsigmask(&setup.attr, &no_signals);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGPIPE);
  posix_spawnattr_setsigdefault(&setup.attr, &defaults);
  posix_spawnattr_setflags(&setup.attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);

  const int error = ::posix_spawnp(&pid_, args[0], actions, &setup.attr, args.data(), environ);
  // the child's ends: only the child may hold them, so its exit turns writes into EPIPE and
  // reads into end of file
  closeQuietly(in_pipe[0]);
  closeQuietly(out_pipe[1]);
  closeQuietly(output_file);
  if (error != 0) {
    pid_ = -1;
    closeQuietly(in_pipe[1]);
    closeQuietly(out_pipe[0]);
    if (error == ENOENT || error == EACCES) {
      const char* path = std::getenv("PATH");
      throw ProcessError(
          argv_[0] + ": not found on PATH (" + (path != nullptr ? path : "unset") + ")", true);
    }
    throw ProcessError(argv_[0] + ": cannot start: " + std::strerror(error), false);
  }
  stdin_fd_ = in_pipe[1];
  stdout_fd_ = out_pipe[0];
}

ChildProcess::~ChildProcess() {
  closeFd(stdin_fd_);
  closeFd(stdout_fd_);
  kill();
}

void ChildProcess::closeFd(int& fd) {
  closeQuietly(fd);
  fd = -1;
}

void ChildProcess::closeStdin() { closeFd(stdin_fd_); }

std::string ChildProcess::readOutput() {
  std::string output;
  if (stdout_fd_ < 0) {
    return output;
  }
  char buffer[4096];
  while (true) {
    const ssize_t n = ::read(stdout_fd_, buffer, sizeof(buffer));
    if (n > 0) {
      output.append(buffer, static_cast<std::size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      break;
    }
  }
  closeFd(stdout_fd_);
  return output;
}

bool ChildProcess::waitFor(std::chrono::milliseconds timeout) {
  if (reaped_) {
    return true;
  }
  const auto deadline = Clock::now() + timeout;
  while (true) {
    const pid_t r = ::waitpid(pid_, &status_, WNOHANG);
    if (r == pid_) {
      reaped_ = true;
      return true;
    }
    if (r < 0 && errno != EINTR) {
      // ECHILD: this process ignores SIGCHLD, so the kernel reaped the child and its status is
      // gone; it has ended, and callers see failures through their pipes
      status_ = 0;
      reaped_ = true;
      return true;
    }
    if (Clock::now() >= deadline) {
      return false;
    }
    std::this_thread::sleep_for(kPollInterval);
  }
}

int ChildProcess::wait() {
  while (!reaped_) {
    const pid_t r = ::waitpid(pid_, &status_, 0);
    if (r == pid_) {
      reaped_ = true;
    } else if (r < 0 && errno != EINTR) {
      status_ = 0;  // ECHILD, as in waitFor
      reaped_ = true;
    }
  }
  return exitCode();
}

void ChildProcess::kill() {
  if (pid_ > 0 && !reaped_) {
    ::kill(pid_, SIGKILL);
    wait();
  }
}

int ChildProcess::exitCode() const {
  if (WIFEXITED(status_)) {
    return WEXITSTATUS(status_);
  }
  return WIFSIGNALED(status_) ? 128 + WTERMSIG(status_) : status_;
}

std::string ChildProcess::describeExit() const {
  if (!reaped_) {
    return "is still running";
  }
  if (WIFEXITED(status_)) {
    return "exited with status " + std::to_string(WEXITSTATUS(status_));
  }
  if (WIFSIGNALED(status_)) {
    const int sig = WTERMSIG(status_);
    const char* name = ::strsignal(sig);
    return "was killed by signal " + std::to_string(sig) + " (" + (name ? name : "?") + ")";
  }
  return "ended with wait status " + std::to_string(status_);
}

int runProgram(const std::vector<std::string>& argv, const std::string& output_path) {
  try {
    Redirects redirects;
    redirects.output_path = output_path;
    ChildProcess child(argv, redirects);
    return child.wait();
  } catch (const ProcessError& e) {
    if (e.notFound()) {
      return kProgramNotFound;
    }
    throw;
  }
}

}  // namespace aerobull::process
