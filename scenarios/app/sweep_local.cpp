// `aerobull sweep GRID` on this machine (whole grid or one --shard), `sweep merge`, and
// `sweep --bench`.
#include <sys/resource.h>
#include <unistd.h>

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
#include "sweep_command.hpp"

namespace aerobull::app {
namespace {

namespace fs = std::filesystem;
using namespace scenarios::sweep;

struct ShardSpec {
  int shard = 0, shards = 1;
};

std::optional<ShardSpec> parseShard(const std::string& text) {
  static const std::regex kShard(R"((\d{1,6})/(\d{1,6}))");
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
  if (!args.shard.empty() && !parseShard(args.shard)) return std::nullopt;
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
    writeSweepOutputs(out_dir, results, plots);
  } catch (const std::exception& e) {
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
  const ShardSpec spec = args.shard.empty() ? ShardSpec{} : *parseShard(args.shard);
  const std::string out = args.out_dir.empty() ? "out/sweeps/" + grid->name : args.out_dir;
  const int total = static_cast<int>(grid->points.size());
  const std::vector<int> indices = shardIndices(total, spec.shard, spec.shards);
  const int jobs = sweepJobs(args);

  Shard shard;
  shard.shard = spec.shard;
  shard.shards = spec.shards;
  const auto start = std::chrono::steady_clock::now();
  try {
    const CompiledScene scene(grid->points.front().scenario.scene_path);
    if (!makeOutputDir(out)) return kExitCouldNotRun;
    shard.header = headerOf(*grid, scene.hash());
    const std::string label = args.shard.empty() ? grid->name : grid->name + " shard " + args.shard;
    SweepProgress progress(progressWanted(args.progress), label, static_cast<int>(indices.size()));
    shard.points = runPoints(*grid, scene, indices, jobs, progress);
  } catch (const std::exception& e) {
    std::cerr << "aerobull sweep: " << e.what() << "\n";
    return kExitCouldNotRun;
  }
  std::fprintf(stderr, "%s: %zu points on %d jobs in %.1f s\n", grid->name.c_str(), indices.size(),
               jobs, secondsSince(start));

  if (!args.shard.empty()) {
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
  return writeSweep(mergeShards({shard}, {"(local run)"}), out, !args.no_plots);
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
