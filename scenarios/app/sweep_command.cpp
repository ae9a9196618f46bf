// `aerobull sweep GRID.yaml` and `aerobull sweep merge DIR...`: the command line only; the work
// is in sweep_local.cpp and sweep_slurm.cpp.
#include "sweep_command.hpp"

#include <cstdio>
#include <memory>
#include <regex>

namespace aerobull::app {
namespace {

// a value as one line of a message: control characters (a newline that would start another
// #SBATCH line) written as \n, \t or \xHH
std::string oneLine(const std::string& text) {
  std::string out;
  for (const unsigned char c : text) {
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c < 0x20 || c == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

// A validator that accepts what `pattern` matches whole and else says what is allowed.
CLI::Validator regexValidator(const std::regex& pattern, const std::string& what,
                              const std::string& allowed, const std::string& name) {
  return CLI::Validator(
      [&pattern, what, allowed](std::string& text) -> std::string {
        return std::regex_match(text, pattern)
                   ? ""
                   : "'" + oneLine(text) + "' is not " + what + " (allowed: " + allowed + ")";
      },
      name, name);
}

// sbatch's partition names: letters, digits, '_', '-', '.', a comma-separated list of them
const CLI::Validator& slurmPartitionValidator() {
  static const std::regex kPartitions(R"([A-Za-z0-9_.-]+(,[A-Za-z0-9_.-]+)*)");
  static const CLI::Validator validator = regexValidator(
      kPartitions, "a partition name", "letters, digits, _ - ., comma-separated", "PARTITION");
  return validator;
}

// sbatch --time: MM, MM:SS, HH:MM:SS, D-HH, D-HH:MM, D-HH:MM:SS, or UNLIMITED / INFINITE
const CLI::Validator& slurmTimeValidator() {
  static const std::regex kTime(
      R"(\d+|\d+:\d+|\d+:\d+:\d+|\d+-\d+|\d+-\d+:\d+|\d+-\d+:\d+:\d+|UNLIMITED|INFINITE)");
  static const CLI::Validator validator = regexValidator(
      kTime, "a Slurm time", "MM, MM:SS, HH:MM:SS, D-HH, D-HH:MM, D-HH:MM:SS, UNLIMITED", "TIME");
  return validator;
}

}  // namespace

CommandRunner registerSweepCommands(CLI::App& app, const Paths& paths) {
  auto args = std::make_shared<SweepArgs>();
  auto* sweep = app.add_subcommand(
      "sweep",
      "run a grid of pushing scenarios (force and stability maps) on all cores, as shards, or "
      "as a Slurm job array; exit 0 when every point ran (unstable points are results)");
  sweep->add_option("grid", args->grid, "grid file (scenarios/sweeps/README.md)");
  sweep->add_option("--out", args->out_dir, "output folder (default out/sweeps/<grid name>)")
      ->check(nonEmptyPath());
  sweep->add_option("--jobs,-j", args->jobs, "worker threads (default: the core count)")
      ->check(CLI::Range(1, 1024));
  sweep->add_option("--shard", args->shard,
                    "run only shard I of N (0 <= I < N): writes shard-I-of-N.json for merge");
  auto* resume = sweep->add_option(
      "--resume", args->resume,
      "output folder of an interrupted sweep of this grid: run only the points missing from "
      "its points/ records, then write the outputs (byte-identical to a run in one go); with "
      "--shard, only that shard's points; with --slurm, submit only the array tasks whose "
      "shards are missing (each resumes from its points' records)");
  resume->check(nonEmptyPath());
  sweep->add_flag("--yes", args->yes, "run a grid of more than --max-points points");
  sweep
      ->add_option("--max-points", args->max_points,
                   "largest grid that runs without --yes (default 500)")
      ->check(CLI::Range(1, 100000000));
  sweep->add_flag("--progress", args->progress, "progress line even when stderr is not a terminal");
  sweep->add_flag("--no-plots", args->no_plots, "skip the PNG maps");
  auto* bench = sweep->add_flag("--bench", args->bench,
                                "measure points per second with --jobs 1 and --jobs N (default "
                                "2), write nothing");
  sweep->add_option("--bench-points", args->bench_points, "points to time (default: all)")
      ->check(CLI::Range(1, 100000000))
      ->needs(bench);
  auto* slurm = sweep->add_flag("--slurm", args->slurm,
                                "submit as a Slurm job array (one task per shard), merge with "
                                "--wait");
  // both go into #SBATCH lines, which sbatch reads without a shell: nothing but their own syntax
  sweep->add_option("--partition", args->partition, "Slurm partition (or NAME,NAME)")
      ->needs(slurm)
      ->check(slurmPartitionValidator());
  sweep->add_option("--time", args->time, "Slurm time limit per task (sbatch --time)")
      ->needs(slurm)
      ->check(slurmTimeValidator());
  sweep->add_option("--shards", args->shards, "array tasks (default: min(points, 32))")
      ->check(CLI::Range(1, 100000))
      ->needs(slurm);
  sweep
      ->add_option("--cpus-per-task", args->cpus_per_task,
                   "CPUs per task; each task runs that many jobs (default 1)")
      ->check(CLI::Range(1, 1024))
      ->needs(slurm);
  sweep->add_flag("--dry-run", args->dry_run, "print the sbatch script, submit nothing")
      ->needs(slurm);
  sweep->add_flag("--wait", args->wait, "wait for the array, then merge into --out")->needs(slurm);
  slurm->excludes(bench);
  resume->excludes(bench);

  auto* merge = sweep->add_subcommand(
      "merge", "combine shard outputs (shard-I-of-N.json) into sweep.csv, sweep.json and maps");
  merge->add_option("dirs", args->merge_dirs, "folders (or files) holding the shards")->required();
  merge->add_option("--out", args->out_dir, "output folder (default: the first folder)")
      ->check(nonEmptyPath());
  merge->add_flag("--no-plots", args->no_plots, "skip the PNG maps");

  return [sweep, merge, args, &paths] {
    if (!*sweep) return -1;
    if (*merge) return sweepMerge(*args);
    if (args->grid.empty()) {
      std::cerr << "sweep: grid: missing (allowed: a grid file, or `sweep merge DIR...`)\n";
      return kExitInvalidInput;
    }
    if (args->slurm) return sweepSlurm(paths, *args);
    if (args->bench) return sweepBench(paths, *args);
    return sweepLocal(paths, *args);
  };
}

}  // namespace aerobull::app
