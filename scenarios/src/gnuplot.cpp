#include "aerobull/scenarios/gnuplot.hpp"

#include <chrono>
#include <filesystem>
#include <stdexcept>

#include "aerobull/process/child_process.hpp"
#include "aerobull/scenarios/outputs.hpp"

namespace aerobull::scenarios {
namespace {

namespace fs = std::filesystem;

// how often a running gnuplot's caller looks at the stop flag: a plot of an hour-long run
// takes gnuplot tens of seconds, a stop must not wait for it
constexpr std::chrono::milliseconds kStopPollInterval{20};

bool stopRequested(const std::atomic<bool>* stop) { return stop != nullptr && stop->load(); }

}  // namespace

void drawWithGnuplot(const std::string& dir_path, const std::string& file,
                     const std::function<std::string(const std::string& tmp_png)>& script_for,
                     const std::atomic<bool>* stop) {
  const fs::path dir(dir_path);
  const fs::path tmp_png = dir / ("." + file + ".tmp.png");
  const fs::path script = dir / ("." + file + ".gp");
  const fs::path log = dir / ("." + file + ".log");
  const auto interrupted = [&] {
    std::error_code ec;
    for (const fs::path& p : {tmp_png, script, log}) fs::remove(p, ec);
    return std::runtime_error("plots: interrupted while drawing " + file + " (gnuplot ended)");
  };
  if (stopRequested(stop)) throw interrupted();
  writeFileAtomically(script.string(), script_for(tmp_png.string()));
  int rc = 0;
  try {
    process::Redirects redirects;
    redirects.output_path = log.string();
    process::ChildProcess gnuplot({"gnuplot", script.string()}, redirects);
    while (!gnuplot.waitFor(kStopPollInterval)) {
      if (stopRequested(stop)) {
        gnuplot.kill();
        throw interrupted();
      }
    }
    rc = gnuplot.exitCode();
  } catch (const process::ProcessError& e) {
    if (!e.notFound()) {
      std::error_code ec;
      fs::remove(script, ec);
      throw std::runtime_error("plots: " + std::string(e.what()));
    }
    rc = process::kProgramNotFound;
  }
  std::error_code ec;
  fs::remove(script, ec);
  if (rc == process::kProgramNotFound) {
    fs::remove(log, ec);
    throw std::runtime_error(
        "plots: gnuplot not found on PATH (scripts/setup installs gnuplot-nox)");
  }
  if (rc != 0) {
    fs::remove(tmp_png, ec);
    throw std::runtime_error("plots: gnuplot failed on " + file + " (exit " + std::to_string(rc) +
                             "), see " + log.string());
  }
  fs::remove(log, ec);
  fs::rename(tmp_png, dir / file, ec);
  if (ec) throw std::runtime_error((dir / file).string() + ": cannot rename into place");
}

}  // namespace aerobull::scenarios
