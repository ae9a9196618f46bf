#include "aerobull/scenarios/gnuplot.hpp"

#include <filesystem>
#include <stdexcept>

#include "aerobull/process/child_process.hpp"
#include "aerobull/scenarios/outputs.hpp"

namespace aerobull::scenarios {

void drawWithGnuplot(const std::string& dir_path, const std::string& file,
                     const std::function<std::string(const std::string& tmp_png)>& script_for) {
  namespace fs = std::filesystem;
  const fs::path dir(dir_path);
  const fs::path tmp_png = dir / ("." + file + ".tmp.png");
  const fs::path script = dir / ("." + file + ".gp");
  const fs::path log = dir / ("." + file + ".log");
  writeFileAtomically(script.string(), script_for(tmp_png.string()));
  const int rc = process::runProgram({"gnuplot", script.string()}, log.string());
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
