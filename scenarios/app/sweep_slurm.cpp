// `aerobull sweep GRID --slurm`: the sweep as a Slurm job array, one task per shard; with
// --wait, the tasks are checked and their shards merged into the sweep's outputs.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <regex>

#include "aerobull/scenarios/outputs.hpp"
#include "aerobull/scenarios/status_line.hpp"
#include "aerobull/scenarios/sweep/executor.hpp"
#include "aerobull/scenarios/sweep/slurm.hpp"
#include "aerobull/scenarios/sweep/sweep_result.hpp"
#include "sweep_command.hpp"

namespace aerobull::app {
namespace {

namespace fs = std::filesystem;
using namespace scenarios::sweep;

// one task per point up to this many: beyond it, tasks of several points amortise the start
constexpr int kDefaultSlurmShards = 32;
// squeue is cheap (~10 ms); a short poll ends the wait within a fraction of a second of the job
constexpr double kPollInterval_s = 0.5;

std::string absolute(const std::string& p) { return fs::absolute(p).lexically_normal().string(); }

// earlier shards and task logs in the sweep's folder would be merged with this run's
void removeStale(const std::string& dir, const std::regex& name) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (std::regex_match(e.path().filename().string(), name)) fs::remove(e.path(), ec);
  }
}

// every task's shard merged into the sweep's outputs
int mergeInto(const SlurmJob& job, bool plots) {
  try {
    return writeSweep(mergeShards(std::vector<std::string>{shardsDir(job)}), job.out_dir, plots);
  } catch (const MergeError& e) {
    for (const auto& m : e.messages()) std::cerr << m << "\n";
    return kExitCouldNotRun;
  }
}

// --resume: the tasks whose shard is missing from the sweep's shards/ folder. The shards there
// must be this grid's and of job.shards; else one line naming the file, and nullopt.
std::optional<std::vector<int>> missingTasks(const Grid& grid, const SlurmJob& job) {
  if (!fs::is_directory(shardsDir(job))) {
    std::cerr << "--resume: " << shardsDir(job)
              << ": no such folder (allowed: the --out of an earlier --slurm run of this grid)\n";
    return std::nullopt;
  }
  const SweepHeader header =
      headerOf(grid, CompiledScene(grid.points.front().scenario.scene_path).hash());
  static const std::regex kName(R"(shard-\d+-of-\d+\.json)");
  std::vector<char> have(static_cast<std::size_t>(job.shards), 0);
  for (const auto& entry : fs::directory_iterator(shardsDir(job))) {
    const std::string file = entry.path().string();
    if (!std::regex_match(entry.path().filename().string(), kName)) continue;
    try {
      const Shard shard = loadShard(file);
      requireSameSweep(file, header, shard.header);
      if (shard.shards != job.shards || shard.shard < 0 || shard.shard >= shard.shards) {
        throw MergeError({file + ": a shard of " + std::to_string(shard.shards) +
                          ", not of --shards " + std::to_string(job.shards) +
                          " (allowed: the --shards of the first submission)"});
      }
      have[static_cast<std::size_t>(shard.shard)] = 1;
    } catch (const MergeError& e) {
      for (const auto& m : e.messages()) std::cerr << m << "\n";
      return std::nullopt;
    }
  }
  std::vector<int> missing;
  for (int task = 0; task < job.shards; ++task) {
    if (!have[static_cast<std::size_t>(task)]) missing.push_back(task);
  }
  return missing;
}

}  // namespace

int sweepSlurm(const Paths& paths, const SweepArgs& args) {
  const std::optional<Grid> grid = loadSweepGrid(paths, args);
  if (!grid) return kExitInvalidInput;
  if (!args.shard.empty()) {
    std::cerr << "--shard: not with --slurm (allowed: --shards N, each array task runs one "
                 "shard)\n";
    return kExitInvalidInput;
  }
  SlurmJob job;
  job.executable = fs::read_symlink("/proc/self/exe").string();
  job.models_dir = absolute(paths.models_dir);
  job.scenarios_dir = absolute(paths.scenarios_dir);
  job.grid_path = absolute(args.grid);
  const bool resume = !args.resume.empty();
  if (resume && !args.out_dir.empty() && !sameFolder(args.out_dir, args.resume)) {
    std::cerr << "--resume: " << args.resume << " is not --out " << args.out_dir
              << " (allowed: --resume DIR alone: DIR is the output folder)\n";
    return kExitInvalidInput;
  }
  job.out_dir = absolute(resume                 ? args.resume
                         : args.out_dir.empty() ? "out/sweeps/" + grid->name
                                                : args.out_dir);
  job.job_name = grid->name;
  const int points = static_cast<int>(grid->points.size());
  if (args.shards > points) {
    std::cerr << "--shards: " << args.shards << " is more than the grid's " << points
              << " points (allowed: 1 .. " << points << ")\n";
    return kExitInvalidInput;
  }
  job.shards = args.shards > 0 ? args.shards : std::min(points, kDefaultSlurmShards);
  job.cpus_per_task = args.cpus_per_task;
  job.partition = args.partition;
  job.time = args.time;
  if (job.out_dir.find_first_of(" \t\n") != std::string::npos) {
    std::cerr << "--out: " << job.out_dir
              << ": white space in the path (allowed: a path without spaces; #SBATCH lines "
                 "are not shell-quoted)\n";
    return kExitInvalidInput;
  }
  if (resume) {
    // each task's shard is its record: resubmit only the tasks that left none
    std::optional<std::vector<int>> missing;
    try {
      missing = missingTasks(*grid, job);
    } catch (const std::exception& e) {
      std::cerr << "aerobull sweep: " << e.what() << "\n";
      return kExitCouldNotRun;
    }
    if (!missing) return kExitInvalidInput;
    if (missing->empty()) {
      std::printf("every shard of %s is in %s/: nothing to submit\n", grid->name.c_str(),
                  shardsDir(job).c_str());
      if (args.dry_run) return kExitOk;
      return mergeInto(job, !args.no_plots);
    }
    job.tasks = *missing;
    job.resume = true;
  }
  const std::string script = sbatchScript(job);
  if (args.dry_run) {
    std::cout << script;
    return kExitOk;
  }

  // the folders the tasks write into must exist before they start
  if (!makeOutputDir(shardsDir(job)) || !makeOutputDir(logsDir(job))) return kExitCouldNotRun;
  if (!resume) {
    removeStale(shardsDir(job), std::regex(R"(shard-\d+-of-\d+\.json)"));
    removeStale(logsDir(job), std::regex(R"(task-\d+\.log)"));
    // the points' records of an earlier array (another grid, maybe) are not this one's
    std::error_code ec;
    fs::remove_all(fs::path(shardsDir(job)) / kPointRecordsFolder, ec);
  }
  const std::string script_path = (fs::path(logsDir(job)) / "sweep.sbatch").string();
  std::string job_id;
  try {
    scenarios::writeFileAtomically(script_path, script);
    job_id = submitJob(script_path, (fs::path(logsDir(job)) / "sbatch.log").string());
  } catch (const SlurmError& e) {
    for (const auto& m : e.messages()) std::cerr << m << "\n";
    return kExitCouldNotRun;
  } catch (const std::exception& e) {
    std::cerr << "aerobull sweep: " << e.what() << "\n";
    return kExitCouldNotRun;
  }
  if (job.tasks.empty()) {
    std::printf("submitted Slurm job %s: %d array tasks of %s, logs in %s/\n", job_id.c_str(),
                job.shards, grid->name.c_str(), logsDir(job).c_str());
  } else {
    std::printf(
        "submitted Slurm job %s: the %zu of %d array tasks of %s whose shards are missing, "
        "logs in %s/\n",
        job_id.c_str(), job.tasks.size(), job.shards, grid->name.c_str(), logsDir(job).c_str());
  }
  if (!args.wait) {
    std::printf("when it has finished: aerobull sweep merge %s --out %s\n", shardsDir(job).c_str(),
                job.out_dir.c_str());
    return kExitOk;
  }

  scenarios::StatusLine status(args.progress || isatty(STDERR_FILENO), isatty(STDERR_FILENO));
  std::string last_states;
  try {
    waitForJob(job_id, logsDir(job), kPollInterval_s, [&](const std::vector<std::string>& states) {
      std::map<std::string, int> count;
      for (const std::string& s : states) ++count[s];
      std::string line;
      for (const auto& [state, n] : count) line += " " + std::to_string(n) + " " + state;
      // a change of the tasks' states is a milestone: a log gets a line for each
      if (!status.due(/*milestone=*/line != last_states)) return;
      last_states = line;
      status.draw("[slurm job " + job_id + "]" + line);
    });
  } catch (const SlurmError& e) {
    for (const auto& m : e.messages()) std::cerr << m << "\n";
    return kExitCouldNotRun;
  }
  status.finish();

  // every task must have completed and left its shard
  std::map<int, TaskState> states;
  for (const TaskState& t : taskStates(job_id, logsDir(job))) states[t.task] = t;
  std::vector<std::string> failures;
  for (int task = 0; task < job.shards; ++task) {
    const bool wrote = fs::exists(fs::path(shardsDir(job)) / shardFileName(task, job.shards));
    const auto it = states.find(task);
    const bool completed = it == states.end() || it->second.state == "COMPLETED";
    if (wrote && completed) continue;
    const std::string state =
        it == states.end() ? "unknown" : it->second.state + ", exit " + it->second.exit_code;
    const std::string said = lastLine(taskLog(job, task));
    failures.push_back("slurm: task " + std::to_string(task) + " of job " + job_id + " failed (" +
                       state + (wrote ? "" : ", no shard written") + "): see " +
                       taskLog(job, task) + (said.empty() ? "" : ": " + said));
  }
  if (!failures.empty()) {
    for (const auto& f : failures) std::cerr << f << "\n";
    return kExitCouldNotRun;
  }
  return mergeInto(job, !args.no_plots);
}

}  // namespace aerobull::app
