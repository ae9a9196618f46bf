// Which camera a render uses: one of the model's cameras, a free camera, or a free camera that
// follows a body. Parsed from the `--camera` command-line value and resolved against a model.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace aerobull::render {

/// A camera request, independent of any model until resolve() turns it into an mjvCamera.
struct CameraSpec {
  enum class Mode {
    kDefaultFree,  ///< MuJoCo's default free camera, framing the whole model (stat.center/extent)
    kFree,         ///< free camera at lookat/distance/azimuth/elevation
    kNamed,        ///< a <camera> of the model, by name (e.g. the scene's side camera)
    /// free camera at distance/azimuth/elevation from a body's frame origin, re-aimed at it
    /// every frame (exactly, unlike MuJoCo's filtered tracking camera: see OffscreenRenderer)
    kTracking,
  };

  Mode mode = Mode::kDefaultFree;
  std::string name;                         ///< kNamed: camera name; kTracking: body name
  std::array<double, 3> lookat_m{0, 0, 0};  ///< kFree: point looked at, world frame [m]
  /// kFree, kTracking: distance from the look-at point [m]; <= 0 means 1.5 x model extent,
  /// MuJoCo's default free-camera distance.
  double distance_m = 0.0;
  double azimuth_deg = 90.0;     ///< about world z, 0 looks along +x (MuJoCo convention) [deg]
  double elevation_deg = -20.0;  ///< negative looks down [deg]

  /// MuJoCo's default free camera.
  static CameraSpec defaultFree();
  /// The model camera called `camera_name`.
  static CameraSpec named(std::string camera_name);
  /// A free camera looking at `lookat_m` from `distance_m` at the given angles.
  static CameraSpec free(const std::array<double, 3>& lookat_m, double distance_m,
                         double azimuth_deg, double elevation_deg);
  /// A free camera that follows body `body_name` (its frame origin, e.g. O_B for `base`).
  static CameraSpec tracking(std::string body_name, double distance_m = 0.0,
                             double azimuth_deg = 90.0, double elevation_deg = -20.0);
};

/// Parses a `--camera` value:
///   "" or "free"                         default free camera
///   "free:X,Y,Z,DIST,AZ_DEG,EL_DEG"      free camera, lengths in m, angles in degrees
///   "track:BODY[,DIST,AZ_DEG,EL_DEG]"    tracking camera following BODY (e.g. "track:base")
///   "track"                              the model camera "tracking" (the vehicle model's camera
///                                        that follows it with the wall in view)
///   "camera:NAME" or "NAME"              the model camera NAME (pushing scene: side, overview;
///                                        vehicle: tracking)
/// @throws std::invalid_argument with a one-line message on a malformed value.
CameraSpec parseCameraSpec(std::string_view text);

/// Parses a comma-separated list of --camera values, one per view, left to right
/// ("tracking,side"); a comma followed by a number belongs to a free:/track: value. One value
/// gives one view.
/// @throws std::invalid_argument as parseCameraSpec, or for an empty view.
std::vector<CameraSpec> parseCameraViews(std::string_view text);

/// One line listing the --camera vocabulary for --help texts (run and render share it).
const char* cameraHelp();

/// Turns a spec into an mjvCamera for model `m` (kTracking gives an mjCAMERA_TRACKING camera;
/// OffscreenRenderer turns it into an exactly following free camera).
/// @throws RenderError when the named camera or body does not exist (the message lists every
/// valid --camera value for this model, or says which body is missing).
mjvCamera resolveCamera(const mjModel* m, const CameraSpec& spec);

}  // namespace aerobull::render
