#include "aerobull/scenarios/sweep/slurm.hpp"

#include <cctype>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "aerobull/process/child_process.hpp"

namespace aerobull::scenarios::sweep {
namespace {

namespace fs = std::filesystem;

std::string readAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) {
    if (!l.empty()) out.push_back(l);
  }
  return out;
}

// Slurm job names: keep them to characters every shell and squeue column shows plainly
std::string jobNameOf(const std::string& name) {
  std::string out;
  for (char c : name)
    out +=
        (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.') ? c : '_';
  return out;
}

std::string field(const std::string& record, const std::string& key) {
  const auto at = record.find(" " + key + "=");
  if (at == std::string::npos) return "";
  const auto start = at + key.size() + 2;
  return record.substr(start, record.find(' ', start) - start);
}

// sbatch --array: "0-7", or the tasks listed ("1,4")
std::string arrayOf(const SlurmJob& job) {
  if (job.tasks.empty()) return "0-" + std::to_string(job.shards - 1);
  std::string out;
  for (int t : job.tasks) out += (out.empty() ? "" : ",") + std::to_string(t);
  return out;
}

}  // namespace

std::string shardsDir(const SlurmJob& job) { return (fs::path(job.out_dir) / "shards").string(); }
std::string logsDir(const SlurmJob& job) { return (fs::path(job.out_dir) / "slurm").string(); }
std::string taskLog(const SlurmJob& job, int task) {
  return (fs::path(logsDir(job)) / ("task-" + std::to_string(task) + ".log")).string();
}

std::string shellQuote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string sbatchScript(const SlurmJob& job) {
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# written by aerobull sweep --slurm: one array task per shard of " << job.grid_path << "\n"
    << "#SBATCH --job-name=aerobull-sweep-" << jobNameOf(job.job_name) << "\n"
    << "#SBATCH --array=" << arrayOf(job) << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=" << job.cpus_per_task
    << "\n"
    // #SBATCH lines are not shell-parsed: the sweep command refuses an --out with white space
    << "#SBATCH --output=" << logsDir(job) << "/task-%a.log\n";
  if (!job.partition.empty()) s << "#SBATCH --partition=" << job.partition << "\n";
  if (!job.time.empty()) s << "#SBATCH --time=" << job.time << "\n";
  s << "set -euo pipefail\n"
    << "exec " << shellQuote(job.executable) << " --models " << shellQuote(job.models_dir)
    << " --scenarios " << shellQuote(job.scenarios_dir) << " sweep " << shellQuote(job.grid_path)
    << " --yes --jobs \"${SLURM_CPUS_PER_TASK:-1}\" \\\n"
    << "  --shard \"${SLURM_ARRAY_TASK_ID}/" << job.shards << "\" "
    << (job.resume ? "--resume " : "--out ") << shellQuote(shardsDir(job)) << "\n";
  return s.str();
}

std::string submitJob(const std::string& script_path, const std::string& log_path) {
  const int rc = process::runProgram({"sbatch", "--parsable", script_path}, log_path);
  if (rc == process::kProgramNotFound) {
    throw SlurmError(
        {"slurm: sbatch not found on PATH (install slurm-client, or run the sweep "
         "without --slurm)"});
  }
  const std::vector<std::string> out = lines(readAll(log_path));
  if (rc != 0) {
    throw SlurmError({"slurm: sbatch refused the job (exit " + std::to_string(rc) + "): " +
                      (out.empty() ? "no message" : out.front()) + " (see " + log_path + ")"});
  }
  // --parsable prints "jobid[;cluster]"; anything before it is a warning
  for (auto it = out.rbegin(); it != out.rend(); ++it) {
    const std::string id = it->substr(0, it->find(';'));
    if (!id.empty() && id.find_first_not_of("0123456789") == std::string::npos) return id;
  }
  throw SlurmError({"slurm: sbatch printed no job id (see " + log_path + ")"});
}

void waitForJob(const std::string& job_id, const std::string& scratch_dir, double poll_s,
                const std::function<void(const std::vector<std::string>&)>& status) {
  const std::string out = (fs::path(scratch_dir) / ".squeue.out").string();
  // sbatch --wait polls at 2, 8, 32 s; a short fixed interval ends the wait with the job
  for (;;) {
    const int rc = process::runProgram({"squeue", "-h", "-j", job_id, "-o", "%T"}, out);
    if (rc == process::kProgramNotFound)
      throw SlurmError({"slurm: squeue not found on PATH (slurm-client)"});
    const std::vector<std::string> states = lines(readAll(out));
    // a finished job leaves the queue: no lines, or "Invalid job id" once slurmctld forgot it
    if (rc != 0 || states.empty()) break;
    if (status) status(states);
    std::this_thread::sleep_for(std::chrono::duration<double>(poll_s));
  }
  std::error_code ignore;
  fs::remove(out, ignore);
}

std::vector<TaskState> taskStates(const std::string& job_id, const std::string& scratch_dir) {
  const std::string out = (fs::path(scratch_dir) / ".scontrol.out").string();
  const int rc = process::runProgram({"scontrol", "-o", "show", "job", job_id}, out);
  std::vector<TaskState> states;
  if (rc == 0) {
    for (const std::string& record : lines(readAll(out))) {
      const std::string task = " " + record;
      const std::string id = field(task, "ArrayTaskId");
      if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos) continue;
      states.push_back({std::stoi(id), field(task, "JobState"), field(task, "ExitCode")});
    }
  }
  std::error_code ignore;
  fs::remove(out, ignore);
  return states;
}

std::string lastLine(const std::string& path) {
  const std::vector<std::string> all = lines(readAll(path));
  return all.empty() ? "" : all.back();
}

}  // namespace aerobull::scenarios::sweep
