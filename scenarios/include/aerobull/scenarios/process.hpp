// Running an external program (gnuplot, sbatch, squeue, scontrol): from an argument vector,
// never through a shell, so file names need no quoting and cannot inject commands.
#pragma once

#include <string>
#include <vector>

namespace aerobull::scenarios {

/// runProgram()'s status when the program could not be started (not on PATH, not executable),
/// as a shell reports it.
inline constexpr int kProgramNotFound = 127;

/// Runs argv[0] (looked up on PATH) with `argv`, stdin from /dev/null, waits for it and returns
/// its exit status (128 + signal when a signal ended it, kProgramNotFound when it did not
/// start). stdout and stderr both go to `output_path` (truncated), or are discarded when it is
/// empty: callers read the file to explain a failure or to parse the answer.
int runProgram(const std::vector<std::string>& argv, const std::string& output_path = "");

}  // namespace aerobull::scenarios
