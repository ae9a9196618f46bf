// Shared pieces of the render/ tests: headless environment, tiny inline models, image
// statistics and running helper programs (ffprobe) with an argument vector.
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "aerobull/render/image.hpp"

namespace aerobull::render::test {

/// A body ("slider", one red box of edge 0.4 m, geom group 2) on a slide joint along world x,
/// starting at x = -1 m; a checker floor (group 0); a side camera "side" 3.5 m from the slider's
/// path; a site actuator "rotor1" on top of the box pushing along +z (the slide joint ignores
/// it). No gravity and no contacts, so the body moves at exactly the qvel the test sets.
extern const char* const kSliderSceneXml;

/// A 5 kg sphere (radius 0.05 m) resting on a floor under gravity: one steady contact.
extern const char* const kContactSceneXml;

/// Edge of the slider's box [m], its start x [m], the side camera's distance from the slider's
/// path [m] and vertical field of view [deg], as written in kSliderSceneXml.
inline constexpr double kSliderBoxEdge_m = 0.4;
inline constexpr double kSliderStartX_m = -1.0;
inline constexpr double kSideCameraDistance_m = 3.5;
inline constexpr double kSideCameraFovy_deg = 45.0;
/// Geom group of the slider's box (hide it with option().geomgroup[kSliderGroup] = 0).
inline constexpr int kSliderGroup = 2;

/// Owns a compiled model and its data.
struct Sim {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  Sim() = default;
  Sim(const Sim&) = delete;
  Sim& operator=(const Sim&) = delete;
  ~Sim();
};

/// Compiles MJCF text (written to a temporary file, removed again). Fails the test on error.
std::unique_ptr<Sim> loadSim(const char* xml);

/// Steps the slider scene, holding the slider's velocity at velocity_m_s, until d->time
/// reaches t_s (within half a step).
void stepSliderTo(Sim& sim, double t_s, double velocity_m_s = 1.0);

/// Variance of the luma (0.299 R + 0.587 G + 0.114 B) over all pixels [grey levels^2].
double lumaVariance(const Image& image);

/// Pixels whose colour differs between a and b by more than `tolerance` in any channel.
std::int64_t differingPixels(const Image& a, const Image& b, int tolerance = 8);

/// Centroid (x, y, pixels from the top-left) of the pixels that differ between a and b;
/// {-1, -1} when none do.
std::pair<double, double> differenceCentroid(const Image& a, const Image& b, int tolerance = 8);

/// Result of running a program.
struct ProgramResult {
  int exit_code = -1;  ///< exit status, or -1 when it could not start or was killed
  std::string output;  ///< its standard output
};

/// Runs argv[0] (looked up on PATH) through process::ChildProcess, capturing standard output
/// (a program that cannot start is a test failure).
ProgramResult runProgram(const std::vector<std::string>& argv);

/// A fresh directory under TMPDIR, removed with its contents at destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  /// Names of the entries in the directory, sorted.
  std::vector<std::string> entries() const;

 private:
  std::string path_;
};

/// True when `text` contains `part`.
inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace aerobull::render::test
