// `aerobull sweep`: what its subcommands share. The command line is in sweep_command.cpp, the
// local and sharded runs, merge and --bench in sweep_local.cpp, the Slurm path in
// sweep_slurm.cpp.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "aerobull/scenarios/sweep/grid.hpp"
#include "aerobull/scenarios/sweep/sweep_result.hpp"
#include "commands.hpp"

namespace aerobull::app {

struct SweepArgs {
  std::string grid;
  std::string out_dir;  ///< default out/sweeps/<grid name>
  int jobs = 0;         ///< 0: the machine's core count
  std::string shard;    ///< "I/N", empty for the whole grid
  std::string resume;   ///< output folder of an interrupted run: compute only its missing points
  bool yes = false;     ///< run a grid above max_points
  int max_points = 500;
  bool progress = false;
  bool no_plots = false;
  bool bench = false;
  int bench_points = 0;  ///< 0: every point
  // Slurm
  bool slurm = false, dry_run = false, wait = false;
  std::string partition, time;
  int shards = 0;  ///< array tasks; 0: min(points, kDefaultSlurmShards)
  int cpus_per_task = 1;
  // merge
  std::vector<std::string> merge_dirs;
};

/// Loads the grid and applies the CLI's checks (--max-points, --shard); prints every problem
/// as one line and returns nullopt on invalid input.
std::optional<scenarios::sweep::Grid> loadSweepGrid(const Paths& paths, const SweepArgs& args);

/// Whether two paths name the same folder ("out/" and "out" do).
bool sameFolder(const std::string& a, const std::string& b);

/// The job count --jobs asks for (0: hardware threads).
int sweepJobs(const SweepArgs& args);

/// Creates the output folder; prints the problem and returns false when it cannot.
bool makeOutputDir(const std::string& dir);

/// Writes the merged results' outputs (all complete before any is in place) and prints the
/// closing summary; returns the exit code (interruptExitCode() when a signal came meanwhile).
int writeSweep(const scenarios::sweep::SweepResults& results, const std::string& out_dir,
               bool plots);

int sweepLocal(const Paths& paths, const SweepArgs& args);
int sweepMerge(const SweepArgs& args);
int sweepBench(const Paths& paths, const SweepArgs& args);
int sweepSlurm(const Paths& paths, const SweepArgs& args);

}  // namespace aerobull::app
