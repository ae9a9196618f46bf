// Running a sweep as a Slurm job array: one array task per shard, each task an
// `aerobull sweep GRID --shard ID/COUNT` run; then waiting for the array and checking its
// tasks. Every program (sbatch, squeue, scontrol) runs from an argument vector, never a shell.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "aerobull/scenarios/multi_message_error.hpp"

namespace aerobull::scenarios::sweep {

/// Anything that keeps a Slurm sweep from completing; one line per problem.
class SlurmError : public MultiMessageError {
 public:
  using MultiMessageError::MultiMessageError;
};

/// What the job script needs; paths absolute (tasks may start in another folder).
struct SlurmJob {
  std::string executable;  ///< the aerobull binary the tasks run
  std::string models_dir, scenarios_dir;
  std::string grid_path;
  std::string out_dir;  ///< the sweep's folder: shards/ and slurm/ go inside
  std::string job_name;
  int shards = 1;  ///< array tasks
  /// The tasks to submit (those whose shard is missing, for --resume); empty: 0 .. shards - 1.
  std::vector<int> tasks;
  /// The tasks run with --resume: each computes only the points missing from the records its
  /// earlier attempt left in shards/points/ (a resubmission after a failure or a time limit).
  bool resume = false;
  int cpus_per_task = 1;  ///< each task runs --jobs SLURM_CPUS_PER_TASK
  std::string partition;  ///< empty: the cluster's default
  std::string time;       ///< per task, sbatch --time syntax; empty: the partition's default
};

std::string shardsDir(const SlurmJob& job);
std::string logsDir(const SlurmJob& job);
/// The log of array task `task`, as the script names it (--output=.../task-%a.log).
std::string taskLog(const SlurmJob& job, int task);

/// Quotes text for a POSIX shell: 'text', with ' written as '\''.
std::string shellQuote(const std::string& text);

/// The sbatch script: #SBATCH lines (array 0..shards-1 or the listed tasks, output, cpus,
/// partition, time), then the task's aerobull command with --shard ${SLURM_ARRAY_TASK_ID}/N
/// (N written out: an array of a few resubmitted tasks still runs shards of N) and --out
/// shards/ (--resume shards/ with job.resume).
std::string sbatchScript(const SlurmJob& job);

/// Submits script_path with `sbatch --parsable`; returns the job id. Throws SlurmError when
/// sbatch is missing or refuses the job (its message, and the log that holds all of it).
std::string submitJob(const std::string& script_path, const std::string& log_path);

/// Polls squeue until the job has left the queue (every poll_s); `status` is called with the
/// queue's task states after each poll (for a progress line).
void waitForJob(const std::string& job_id, const std::string& scratch_dir, double poll_s,
                const std::function<void(const std::vector<std::string>&)>& status);

/// State and exit code of each array task from `scontrol -o show job` (kept by slurmctld for
/// MinJobAge after the end); empty when scontrol cannot tell.
struct TaskState {
  int task = -1;
  std::string state;      ///< COMPLETED, FAILED, CANCELLED, TIMEOUT, ...
  std::string exit_code;  ///< "code:signal"
};
std::vector<TaskState> taskStates(const std::string& job_id, const std::string& scratch_dir);

/// Last non-empty line of a file ("" when unreadable): what a failed task said last.
std::string lastLine(const std::string& path);

}  // namespace aerobull::scenarios::sweep
