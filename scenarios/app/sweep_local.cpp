// `aerobull sweep GRID` on this machine (whole grid or one --shard), `sweep merge`, and
// `sweep --bench`.
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <regex>
#include <thread>

#include "aerobull/scenarios/outputs.hpp"
#include "aerobull/scenarios/scenario_loader.hpp"
#include "aerobull/scenarios/sweep/executor.hpp"
#include "aerobull/scenarios/sweep/sweep_outputs.hpp"
#include "interrupt.hpp"
#include "staged_output.hpp"
#include "sweep_command.hpp"

namespace aerobull::app {
namespace {

namespace fs = std::filesystem;
using namespace scenarios::sweep;

struct ShardSpec {
  int shard = 0, shards = 1;
};

// --shard I/N of a grid of `points` points: N at most the point count (a shard of none would
// be an array task that runs nothing)
std::optional<ShardSpec> parseShard(const std::string& text, int points) {
  static const std::regex kShard(R"((\d{1,9})/(\d{1,9}))");
  std::smatch m;
  if (!std::regex_match(text, m, kShard)) {
    std::cerr << "--shard: '" << text << "' is not I/N (allowed: I/N with 0 <= I < N)\n";
    return std::nullopt;
  }
  ShardSpec s{std::stoi(m[1]), std::stoi(m[2])};
  if (s.shards < 1 || s.shard >= s.shards) {
    std::cerr << "--shard: " << text << ": I must be below N (allowed: I/N with 0 <= I < N)\n";
    return std::nullopt;
  }
  if (s.shards > points) {
    std::cerr << "--shard: " << text << ": N is more than the grid's " << points
              << " points (allowed: N in 1 .. " << points << ")\n";
    return std::nullopt;
  }
  return s;
}

bool progressWanted(bool forced) { return forced || isatty(STDERR_FILENO); }

// CPU time of the whole process (every worker thread) [s]
double cpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  auto s = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * t.tv_usec; };
  return s(u.ru_utime) + s(u.ru_stime);
}

void printFactors(const SweepResults& results) {
  std::printf("%8s %20s %10s\n", "l [m]", "F_max_stable [N]", "F/(m g)");
  for (const ForceFactor& f : forceFactors(results)) {
    std::printf("%8.3f %20.2f %10.3f\n", f.l_m, f.force_max_stable_N, f.factor);
  }
}

}  // namespace

bool sameFolder(const std::string& a, const std::string& b) {
  // the trailing "x" makes "out/" and "out" the same folder
  return (fs::absolute(a) / "x").lexically_normal() == (fs::absolute(b) / "x").lexically_normal();
}

int sweepJobs(const SweepArgs& args) {
  if (args.jobs > 0) return args.jobs;
  return std::max(1u, std::thread::hardware_concurrency());
}

std::optional<Grid> loadSweepGrid(const Paths& paths, const SweepArgs& args) {
  Grid grid;
  try {
    grid = loadGrid(args.grid, paths.scenarios_dir, paths.models_dir);
  } catch (const scenarios::ScenarioError& e) {
    for (const auto& m : e.messages()) std::cerr << m << "\n";
    return std::nullopt;
  }
  const int n = static_cast<int>(grid.points.size());
  if (n > args.max_points && !args.yes) {
    std::cerr << args.grid << ":1: (grid): " << n << " points is more than --max-points "
              << args.max_points << " (allowed: --yes to run them, or a larger --max-points)\n";
    return std::nullopt;
  }
  if (!args.shard.empty() && !parseShard(args.shard, n)) return std::nullopt;
  return grid;
}

bool makeOutputDir(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || access(dir.c_str(), W_OK) != 0) {
    std::cerr << dir << ": cannot create or write the output folder\n";
    return false;
  }
  return true;
}

int writeSweep(const SweepResults& results, const std::string& out_dir, bool plots) {
  try {
    // every file complete before any is in place: an interruption leaves out_dir as it was
    StagedOutput stage(out_dir);
    try {
      writeSweepOutputs(stage.dir(), results, plots, &interruptFlag());
    } catch (const std::exception&) {
      if (!interrupted()) stage.keep();  // the gnuplot log the message names stays
      throw;
    }
    if (interrupted()) return interruptExitCode();
    stage.publish();
  } catch (const std::exception& e) {
    if (interrupted()) return interruptExitCode();
    std::cerr << "aerobull sweep: " << e.what() << "\n";
    return kExitCouldNotRun;
  }
  int unstable = 0;
  for (const PointResult& p : results.points) unstable += p.stable ? 0 : 1;
  std::printf("%s: %zu points, %d unstable (measure phase %s)\n", results.header.grid.c_str(),
              results.points.size(), unstable, results.header.measure_phase.c_str());
  printFactors(results);
  std::printf("outputs in %s/\n", out_dir.c_str());
  return kExitOk;
}

int sweepLocal(const Paths& paths, const SweepArgs& args) {
  const std::optional<Grid> grid = loadSweepGrid(paths, args);
  if (!grid) return kExitInvalidInput;
  const ShardSpec spec = args.shard.empty()
                             ? ShardSpec{}
                             : *parseShard(args.shard, static_cast<int>(grid->points.size()));
  const bool resume = !args.resume.empty();
  if (resume && !args.out_dir.empty() && !sameFolder(args.out_dir, args.resume)) {
    std::cerr << "--resume: " << args.resume << " is not --out " << args.out_dir
              << " (allowed: --resume DIR alone: DIR is the output folder)\n";
    return kExitInvalidInput;
  }
  const std::string out = resume                 ? args.resume
                          : args.out_dir.empty() ? "out/sweeps/" + grid->name
                                                 : args.out_dir;
  if (resume && !fs::is_directory(out)) {
    std::cerr << "--resume: " << out
              << ": no such folder (allowed: the output folder of an interrupted sweep)\n";
    return kExitInvalidInput;
  }
  const int total = static_cast<int>(grid->points.size());
  const std::vector<int> indices = shardIndices(total, spec.shard, spec.shards);
  const int jobs = sweepJobs(args);
  // every finished point is kept at once (OUT/points/): --resume needs no more. The shards of a
  // Slurm array share their --out, so a shard reads and replaces the records of its points only
  const bool whole_grid = args.shard.empty();
  const std::string records_dir = (fs::path(out) / kPointRecordsFolder).string();
  const InterruptHandlers interrupt_handlers;

  Shard shard;
  shard.shard = spec.shard;
  shard.shards = spec.shards;
  std::vector<PointResult> kept;  // records of the earlier run (--resume)
  std::vector<int> todo;
  const auto start = std::chrono::steady_clock::now();
  try {
    const CompiledScene scene(grid->points.front().scenario.scene_path);
    shard.header = headerOf(*grid, scene.hash());
    if (resume) {
      try {
        kept = whole_grid ? loadPointRecords(records_dir, shard.header)
                          : loadPointRecords(records_dir, shard.header, indices);
      } catch (const MergeError& e) {
        for (const auto& m : e.messages()) std::cerr << m << "\n";
        return kExitInvalidInput;
      }
    } else {
      if (!makeOutputDir(out)) return kExitCouldNotRun;
      // a run from zero: no earlier points
      std::error_code ec;
      if (whole_grid) {
        fs::remove_all(records_dir, ec);
      } else {
        removePointRecords(records_dir, total, indices);
      }
    }
    if (!makeOutputDir(records_dir)) return kExitCouldNotRun;
    std::vector<char> done(static_cast<std::size_t>(total), 0);
    for (const PointResult& p : kept) done[static_cast<std::size_t>(p.index)] = 1;
    for (int i : indices) {
      if (!done[static_cast<std::size_t>(i)]) todo.push_back(i);
    }
    PoolHooks hooks;
    hooks.stop = &interruptFlag();
    hooks.finished = [&](const PointResult& p) { writePointRecord(records_dir, shard.header, p); };
    const std::string label = args.shard.empty() ? grid->name : grid->name + " shard " + args.shard;
    SweepProgress progress(progressWanted(args.progress), label, static_cast<int>(todo.size()));
    shard.points = runPoints(*grid, scene, todo, jobs, progress, hooks);
  } catch (const std::exception& e) {
    if (!interrupted()) {
      std::cerr << "aerobull sweep: " << e.what() << "\n";
      return kExitCouldNotRun;
    }
  }
  const auto reportInterrupted = [&](const char* when) {
    // counted on disk (this run's points only): a point that failed meanwhile may have left the
    // pool's result empty
    std::size_t points = 0;
    std::error_code ec;
    for (int i : indices) {
      points += fs::exists(fs::path(records_dir) / shardFileName(i, total), ec) ? 1 : 0;
    }
    const std::string shard_arg = whole_grid ? "" : " --shard " + args.shard;
    std::fprintf(stderr,
                 "aerobull sweep: interrupted (%s) %s; %zu of %zu points kept in %s/ (resume "
                 "with --resume %s%s)\n",
                 interruptName(), when, points, indices.size(), records_dir.c_str(), out.c_str(),
                 shard_arg.c_str());
    return interruptExitCode();
  };
  if (interrupted()) {
    char when[64];
    std::snprintf(when, sizeof when, "after %.1f s", secondsSince(start));
    return reportInterrupted(when);
  }
  const std::string resumed =
      kept.empty() ? "" : " (" + std::to_string(kept.size()) + " kept from the earlier run)";
  std::fprintf(stderr, "%s: %zu points on %d jobs in %.1f s%s\n", grid->name.c_str(), todo.size(),
               jobs, secondsSince(start), resumed.c_str());

  // the kept points read back from their records, the new ones from memory: the records hold
  // every number at full precision, so the outputs are the bytes of a one-go run
  for (PointResult& p : kept) shard.points.push_back(std::move(p));
  std::sort(shard.points.begin(), shard.points.end(),
            [](const PointResult& a, const PointResult& b) { return a.index < b.index; });
  if (!whole_grid) {
    const std::string file = (fs::path(out) / shardFileName(spec.shard, spec.shards)).string();
    try {
      scenarios::writeFileAtomically(file, shardJson(shard));
    } catch (const std::exception& e) {
      std::cerr << "aerobull sweep: " << e.what() << "\n";
      return kExitCouldNotRun;
    }
    std::printf("wrote %s (%zu of %d points)\n", file.c_str(), shard.points.size(), total);
    return kExitOk;
  }
  // a one-go run is the single shard of one: the same merge as shards get
  const int rc = writeSweep(mergeShards({shard}, {"(local run)"}), out, !args.no_plots);
  return interrupted() ? reportInterrupted("while writing the outputs") : rc;
}

int sweepMerge(const SweepArgs& args) {
  SweepResults merged;
  try {
    merged = mergeShards(args.merge_dirs);
  } catch (const MergeError& e) {
    for (const auto& m : e.messages()) std::cerr << m << "\n";
    return kExitInvalidInput;
  }
  std::string out = args.out_dir;
  if (out.empty()) {
    const fs::path first(args.merge_dirs.front());
    out = fs::is_directory(first) ? first.string() : first.parent_path().string();
  }
  if (!makeOutputDir(out)) return kExitCouldNotRun;
  return writeSweep(merged, out, !args.no_plots);
}

int sweepBench(const Paths& paths, const SweepArgs& args) {
  const std::optional<Grid> grid = loadSweepGrid(paths, args);
  if (!grid) return kExitInvalidInput;
  const int total = static_cast<int>(grid->points.size());
  const int count = args.bench_points > 0 ? std::min(args.bench_points, total) : total;
  std::vector<int> indices(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) indices[static_cast<std::size_t>(i)] = i;
  // the goal is the speed-up on two cores: --jobs 2 unless told otherwise
  const int jobs = args.jobs > 0 ? args.jobs : 2;

  std::string csv[2];
  double seconds[2] = {0.0, 0.0}, cpu[2] = {0.0, 0.0};
  try {
    const CompiledScene scene(grid->points.front().scenario.scene_path);
    const int job_counts[2] = {1, jobs};
    for (int k = 0; k < 2; ++k) {
      SweepProgress progress(progressWanted(args.progress),
                             "bench jobs " + std::to_string(job_counts[k]), count);
      const auto start = std::chrono::steady_clock::now();
      const double cpu_start = cpuSeconds();
      SweepResults r{headerOf(*grid, scene.hash()),
                     runPoints(*grid, scene, indices, job_counts[k], progress)};
      seconds[k] = secondsSince(start);
      cpu[k] = cpuSeconds() - cpu_start;
      csv[k] = sweepCsv(r);
    }
  } catch (const std::exception& e) {
    std::cerr << "aerobull sweep --bench: " << e.what() << "\n";
    return kExitCouldNotRun;
  }
  const bool same = csv[0] == csv[1];
  std::printf("bench %s: %d points, %u hardware threads\n", grid->name.c_str(), count,
              std::thread::hardware_concurrency());
  // on a shared machine the wall-clock ratio says how many cores the run got, not how well the
  // pool scales: the CPU time per point and the cores used (CPU / wall) tell the two apart
  for (int k = 0; k < 2; ++k) {
    std::printf(
        "  --jobs %d: %7.2f points/s (%.1f s wall, %.2f CPU s per point, %.2f cores used)\n",
        k == 0 ? 1 : jobs, count / seconds[k], seconds[k], cpu[k] / count, cpu[k] / seconds[k]);
  }
  std::printf("  speed-up %.2f, results identical: %s\n", seconds[0] / seconds[1],
              same ? "yes" : "NO");
  return same ? kExitOk : kExitUnstable;
}

}  // namespace aerobull::app
