#include "aerobull/scenarios/sweep/sweep_plots.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "aerobull/scenarios/gnuplot.hpp"
#include "aerobull/scenarios/outputs.hpp"
#include "aerobull/scenarios/sweep/sweep_outputs.hpp"

namespace aerobull::scenarios::sweep {
namespace {

namespace fs = std::filesystem;

constexpr const char* kTerminal = "set terminal pngcairo noenhanced size 1000,750 font 'Sans,10'\n";

struct MapSpec {
  std::string file, title, colour_label, label_format;
  double MapCell::*value;
  std::string palette;  ///< gnuplot palette and colour range
  std::string phase;    ///< the phase the map reads
};

std::string mapScript(const MapSpec& spec, const SweepResults& results, const std::string& png) {
  std::ostringstream g;
  g << kTerminal << "set output '" << png << "'\n"
    << "set title '" << spec.title << " (" << results.header.grid << ", phase " << spec.phase
    << ")'\n"
    << "set xlabel 'delta_p [m]'\nset ylabel 'plate position l [m]'\nset grid\n"
    << "set cblabel '" << spec.colour_label << "'\n"
    << spec.palette << "\nset offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05\n"
    << "$cells << EOD\n";
  for (const MapCell& c : mapCells(results)) {
    const double v = c.*spec.value;
    if (std::isfinite(c.delta_p_m) && std::isfinite(v)) {
      g << c.delta_p_m << " " << c.l_m << " " << v << "\n";
    }
  }
  g << "EOD\n"
    << "plot $cells using 1:2:3 with points pt 5 ps 4 lc palette notitle, "
    << "'' using 1:2:(sprintf('" << spec.label_format << "', $3)) with labels font ',7' notitle\n";
  return g.str();
}

std::string factorScript(const SweepResults& results, const std::string& png) {
  std::ostringstream g;
  g << kTerminal << "set output '" << png << "'\n"
    << "set title 'force-generation factor F_max_stable / (m g) (" << results.header.grid
    << ", m = " << results.header.mass_kg << " kg)'\n"
    << "set xlabel 'plate position l [m]'\nset ylabel 'F_max_stable / (m g)'\nset grid\n"
    << "set yrange [0:*]\nset offsets graph 0.05, graph 0.05, 0, 0\n$f << EOD\n";
  for (const ForceFactor& f : forceFactors(results)) {
    if (std::isfinite(f.factor)) g << f.l_m << " " << f.factor << "\n";
  }
  g << "EOD\nplot $f using 1:2 with linespoints pt 7 ps 1.5 lw 2 notitle\n";
  return g.str();
}

}  // namespace

std::vector<std::string> writeSweepPlots(const std::string& out_dir, const SweepResults& results,
                                         const std::atomic<bool>* stop) {
  const fs::path dir(out_dir);
  const std::string& measure = results.header.measure_phase;
  std::vector<MapSpec> maps = {
      {"force_map.png", "mean pushing force", "force [N]", "%.1f", &MapCell::force_mean_N,
       "set palette rgb 33,13,10\nset cbrange [0:*]", measure},
      {"stability_map.png", "stability: share of stable points", "stable fraction", "%.2f",
       &MapCell::stable_fraction,
       "set palette defined (0 'red', 0.5 'orange', 1 'forest-green')\nset cbrange [0:1]", measure},
      {"speed_ratio_map.png", "largest back-rotor speed ratio", "Omega / Omega_max", "%.2f",
       &MapCell::omega_ratio_max_back, "set palette rgb 7,5,15\nset cbrange [0:1]", measure},
  };
  if (results.header.stability_modes > 0) {
    // the stability margin: red where the least-damped mode is barely damped
    maps.push_back({"damping_map.png", "damping ratio of the least-damped mode", "damping ratio",
                    "%.3f", &MapCell::damping_ratio,
                    "set palette defined (0 'red', 0.5 'orange', 1 'forest-green')\n"
                    "set cbrange [0:*]",
                    results.header.stability_phase});
  }
  std::vector<std::string> written;
  for (const MapSpec& m : maps) {
    drawWithGnuplot(
        dir.string(), m.file,
        [&](const std::string& tmp_png) { return mapScript(m, results, tmp_png); }, stop);
    written.push_back((dir / m.file).string());
  }
  drawWithGnuplot(
      dir.string(), "force_factor.png",
      [&](const std::string& tmp_png) { return factorScript(results, tmp_png); }, stop);
  written.push_back((dir / "force_factor.png").string());
  return written;
}

}  // namespace aerobull::scenarios::sweep
