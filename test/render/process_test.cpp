// process::ChildProcess and runProgram (render/process/): argv without a shell, exit status and
// signals, captured output, the not-found case named, and no child left behind.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <string>

#include "aerobull/process/child_process.hpp"
#include "render_test_support.hpp"

namespace aerobull::process {
namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(Process, ArgumentsReachTheProgramUnquotedAndUnexpanded) {
  Redirects redirects;
  redirects.capture_stdout = true;
  // a shell would expand $HOME and split at the space; an argument vector does neither
  ChildProcess child({"printf", "%s|", "a b", "$HOME", "; echo injected"}, redirects);
  EXPECT_EQ(child.readOutput(), "a b|$HOME|; echo injected|");
  EXPECT_EQ(child.wait(), 0);
  EXPECT_EQ(child.describeExit(), "exited with status 0");
}

TEST(Process, ExitStatusAndSignalAreReported) {
  EXPECT_EQ(runProgram({"sh", "-c", "exit 3"}), 3);
  ChildProcess killed({"sleep", "30"});
  EXPECT_FALSE(killed.waitFor(std::chrono::milliseconds(20)));
  ASSERT_EQ(::kill(killed.pid(), SIGTERM), 0);
  EXPECT_TRUE(killed.waitFor(std::chrono::seconds(10)));
  EXPECT_EQ(killed.exitCode(), 128 + SIGTERM);
  EXPECT_TRUE(contains(killed.describeExit(), "killed by signal 15")) << killed.describeExit();
}

TEST(Process, OutputFileGetsStdoutAndStderr) {
  render::test::TempDir dir;
  const std::string log = dir.file("log.txt");
  ASSERT_EQ(runProgram({"sh", "-c", "echo out; echo err >&2"}, log), 0);
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "out\nerr\n");
}

TEST(Process, StdinPipeFeedsTheChildAndItsEndClosesIt) {
  Redirects redirects;
  redirects.stdin_pipe = true;
  redirects.capture_stdout = true;
  ChildProcess child({"wc", "-c"}, redirects);
  ASSERT_GE(child.stdinFd(), 0);
  ASSERT_EQ(::write(child.stdinFd(), "12345", 5), 5);
  child.closeStdin();
  EXPECT_EQ(child.readOutput(), "5\n");
  EXPECT_EQ(child.wait(), 0);
}

TEST(Process, MissingProgramIsNamedWithThePathSearched) {
  EXPECT_EQ(runProgram({"aerobull-no-such-program"}), kProgramNotFound);
  try {
    ChildProcess child({"aerobull-no-such-program", "x"});
    FAIL() << "started a program that does not exist";
  } catch (const ProcessError& e) {
    EXPECT_TRUE(e.notFound());
    EXPECT_TRUE(contains(e.what(), "aerobull-no-such-program: not found on PATH (")) << e.what();
  }
}

TEST(Process, UnwritableOutputFileIsNotMistakenForAMissingProgram) {
  try {
    runProgram({"true"}, "/nonexistent-dir/log.txt");
    FAIL() << "no error for an output file in a missing directory";
  } catch (const ProcessError& e) {
    EXPECT_FALSE(e.notFound());
    EXPECT_TRUE(contains(e.what(), "cannot open its output file /nonexistent-dir/log.txt"))
        << e.what();
  }
}

TEST(Process, DestroyingARunningChildKillsAndReapsIt) {
  pid_t pid = -1;
  {
    ChildProcess child({"sleep", "30"});
    pid = child.pid();
    ASSERT_GT(pid, 0);
  }
  // reaped: the pid no longer names a process (not even a zombie) of ours
  EXPECT_EQ(::kill(pid, 0), -1);
}

}  // namespace
}  // namespace aerobull::process
