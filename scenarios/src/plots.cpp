#include "aerobull/scenarios/plots.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "aerobull/scenarios/gnuplot.hpp"
#include "aerobull/scenarios/plot_data.hpp"

namespace aerobull::scenarios {
namespace {

namespace fs = std::filesystem;

constexpr const char* kTerminal = "set terminal pngcairo noenhanced size 1200,900 font 'Sans,10'\n";

// the curve of column y over time
std::string overTime(const PlotData& d, const std::string& y) { return d.curve("time_s", y); }

std::string pushPlot(const PlotData& d, const std::string& png) {
  std::ostringstream g;
  g << kTerminal << "set output '" << png << "'\n"
    << "set grid\n"
    << "set multiplot layout 3,1 title 'plate position, setpoint and pushing force'\n"
    << "set ylabel 'l [m]'\nplot " << overTime(d, "plate_m") << " with lines lw 2 title 'l', "
    << overTime(d, "plate_ref_m") << " with lines dt 2 title 'l*'\n"
    << "set ylabel 'delta_p [m]'\nplot " << overTime(d, "delta_p_m")
    << " with lines lw 2 title 'delta_p'\n"
    << "set ylabel 'force [N]'\nset xlabel 'time [s]'\nplot " << overTime(d, "force_N")
    << " with lines lw 1 title 'EE normal force'\n"
    << "unset multiplot\n";
  return g.str();
}

std::string rotorsPlot(const PlotData& d, const std::string& png) {
  std::ostringstream g;
  g << kTerminal << "set output '" << png << "'\n"
    << "set grid\nset yrange [0:1.05]\n"
    << "set title 'rotor speed as a fraction of Omega_max (3,4,5,8 back/tilting)'\n"
    << "set xlabel 'time [s]'\nset ylabel 'Omega / Omega_max'\nplot ";
  for (int i = 1; i <= 8; ++i) {
    const bool back = i == 3 || i == 4 || i == 5 || i == 8;
    g << (i > 1 ? ", " : "") << overTime(d, "rotor" + std::to_string(i) + "_ratio")
      << " with lines lw " << (back ? 2 : 1) << " title 'rotor " << i
      << (back ? " (back)" : " (front)") << "'";
  }
  g << "\n";
  return g.str();
}

std::string attitudePlot(const PlotData& d, const std::string& png) {
  std::ostringstream g;
  g << kTerminal << "set output '" << png << "'\n"
    << "set grid\nset multiplot layout 3,1 title "
       "'attitude: reference (dashed) and actual'\n";
  for (const std::string n : {"roll", "pitch", "yaw"}) {
    g << "set ylabel '" << n << " [deg]'\nplot " << overTime(d, n + "_deg")
      << " with lines lw 2 title '" << n << "', " << overTime(d, n + "_ref_deg")
      << " with lines dt 2 lw 2 title '" << n << "*'\n";
  }
  g << "unset multiplot\n";
  return g.str();
}

// Force per push phase against delta_p. The spread of a phase is its min-max range, drawn as
// a shaded box (its std is a few hundredths of a newton: error bars of it are invisible); the
// key sits below the axes so it never covers a point, and the paper's points carry their value.
std::string forcePlot(const Scenario& scenario, const RunRecord& record, const std::string& png) {
  constexpr double kBoxHalfWidth_m = 0.03;
  std::ostringstream g;
  g << kTerminal << "set output '" << png << "'\n"
    << "set grid\nset key below horizontal box\nset xlabel 'delta_p [m]'\n"
    << "set ylabel 'pushing force [N]'\nset title 'force vs delta_p: " << scenario.name
    << "'\nset xrange [0:1.5]\nset yrange [0:*]\n"
    << "$sim << EOD\n";
  for (const PhaseMetrics& p : record.phases) {
    if (p.push && p.samples > 0) {
      g << p.delta_p_m << " " << p.force_mean_N << " " << p.force_std_N << " "
        << p.settled.force_min_N << " " << p.settled.force_max_N << "\n";
    }
  }
  g << "EOD\n$paper << EOD\n";
  for (const auto& pt : scenario.paper_points) {
    if (std::isfinite(pt.force_N)) g << pt.delta_p_m << " " << pt.force_N << "\n";
  }
  g << "EOD\n"
    << "K = " << scenario.controller.gains.K_N_m.x() << "\nw = " << kBoxHalfWidth_m << "\n"
    << "plot K*x with lines dt 3 lc 'gray' title 'K_x delta_p (impedance law)', "
    << "$sim using 1:2:($1-w):($1+w):4:5 with boxxyerror fs solid 0.35 noborder lc 'skyblue' "
       "title 'simulation min-max (settled window)', "
    << "$sim using 1:2:3 with yerrorbars pt 7 ps 1.2 lw 2 lc 'blue' "
       "title 'simulation mean +- std', "
    << "$paper using 1:2 with points pt 5 ps 1.6 lc 'red' title 'paper', "
    << "$paper using 1:2:(sprintf('paper %.1f N', $2)) with labels left offset 1.5,-0.6 "
       "tc 'red' notitle\n";
  return g.str();
}

}  // namespace

std::vector<std::string> writePlots(const std::string& out_dir, const Scenario& scenario,
                                    const RunRecord& record, const std::atomic<bool>* stop) {
  const fs::path dir(out_dir);
  // hidden beside the plots, like drawWithGnuplot's temporary files; removed when they are drawn
  const PlotData data((dir / "timeseries.csv").string(), (dir / ".plot_data.f64").string(),
                      {"time_s", "plate_m", "plate_ref_m", "delta_p_m", "force_N", "rotor1_ratio",
                       "rotor2_ratio", "rotor3_ratio", "rotor4_ratio", "rotor5_ratio",
                       "rotor6_ratio", "rotor7_ratio", "rotor8_ratio", "roll_deg", "roll_ref_deg",
                       "pitch_deg", "pitch_ref_deg", "yaw_deg", "yaw_ref_deg"});
  struct Plot {
    std::string file, script;
  };
  const std::vector<Plot> plots = {
      {"push.png", ""}, {"rotors.png", ""}, {"attitude.png", ""}, {"force_vs_delta_p.png", ""}};
  std::vector<std::string> written;
  for (const Plot& p : plots) {
    drawWithGnuplot(
        out_dir, p.file,
        [&](const std::string& tmp_png) {
          if (p.file == "push.png") return pushPlot(data, tmp_png);
          if (p.file == "rotors.png") return rotorsPlot(data, tmp_png);
          if (p.file == "attitude.png") return attitudePlot(data, tmp_png);
          return forcePlot(scenario, record, tmp_png);
        },
        stop);
    written.push_back((dir / p.file).string());
  }
  return written;
}

}  // namespace aerobull::scenarios
