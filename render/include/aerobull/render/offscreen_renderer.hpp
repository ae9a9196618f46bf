// Renders a MuJoCo model/data pair into an RGB image without a window: OSMesa context,
// MuJoCo's abstract scene, camera, visual options and GPU-side context in one object.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include "aerobull/render/camera_spec.hpp"
#include "aerobull/render/image.hpp"
#include "aerobull/render/overlays.hpp"

namespace aerobull::render {

class OsmesaContext;

/// How a frame is drawn. Costs measured with llvmpipe on 2 cores (test/bench/render_benchmark):
/// multisampling roughly halves the frame rate, shadows on top of it cost another ~40 %.
struct RenderSettings {
  int width = 1280;   ///< image width [px]
  int height = 720;   ///< image height [px]
  CameraSpec camera;  ///< default: MuJoCo's free camera framing the model
  /// Further views composited to the right of `camera` (e.g. the side camera beside the
  /// tracking one): the frame is cut into 1 + more_views.size() equal columns, one camera each;
  /// the text panel spans the whole frame.
  std::vector<CameraSpec> more_views;
  /// camera and more_views from a --camera value, one view or a list (parseCameraViews).
  /// @throws std::invalid_argument on a malformed value.
  void setViews(std::string_view camera_list);
  /// Offscreen multisamples (MSAA) for anti-aliased edges; 0 or 1 disables multisampling.
  int multisamples = 4;
  bool shadows = true;      ///< shadow maps from lights with castshadow (mjRND_SHADOW)
  bool reflections = true;  ///< reflective materials, e.g. a shiny floor (mjRND_REFLECTION)
  bool skybox = true;       ///< the model's skybox texture, if any (mjRND_SKYBOX)
  /// Where nothing is drawn (the far plane: beyond the floor, above the horizon), a vertical
  /// gradient from sky_top to sky_bottom instead of black; drawn on the GPU before the overlay.
  bool sky = true;
  std::array<float, 3> sky_top{0.62F, 0.70F, 0.80F};     ///< top row colour (RGB, 0..1)
  std::array<float, 3> sky_bottom{0.90F, 0.91F, 0.92F};  ///< bottom row colour
  /// Contact points (mjVIS_CONTACTPOINT) and contact-force arrows in newtons with their value
  /// beside them (addContactForceArrows, sized by `contact`).
  bool contact_forces = true;
  ContactArrowSettings contact;  ///< used when contact_forces is set
  bool rotor_thrust = false;     ///< thrust arrows on the rotor site actuators
  ThrustArrowSettings thrust;    ///< used when rotor_thrust is set
  /// mjr font scale in percent (mjtFontScale: 50, 100, ..., 300); 0 picks it from the height
  /// (100 below 600 px, 150 below 1000 px, 200 above) so the text panel stays readable.
  int font_scale = 0;
  int max_geoms = 5000;  ///< capacity of the abstract scene; extra geoms are not drawn
};

/// Draws frames of one model into an offscreen buffer of exactly the requested size.
///
/// MuJoCo creates its offscreen framebuffer in mjr_makeContext from the model's
/// visual.global.offwidth/offheight and visual.quality.offsamples; the renderer passes
/// mjr_makeContext a shallow copy of the model with those fields set from RenderSettings, so any
/// model renders at any size without editing its MJCF, and checks the framebuffer it got against
/// the viewport rather than rendering a partial image (a viewport larger than the offscreen
/// buffer silently leaves part of the frame unwritten).
///
/// Not thread-safe; use it from one thread at a time. render() makes the renderer's GL context
/// current on the calling thread, so the thread may change between calls as long as calls do
/// not overlap. Meshes and textures are uploaded once: render only models of the same structure
/// as the one given to the constructor (checked: a different model throws).
class OffscreenRenderer {
 public:
  /// @param m the model to render (only read; it may be shared with simulation threads).
  /// @throws RenderError if the size or multisample count is invalid or exceeds what the GL
  /// implementation supports, if OSMesa fails, or if the camera does not exist in the model.
  OffscreenRenderer(const mjModel* m, const RenderSettings& settings);
  ~OffscreenRenderer();

  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;
  OffscreenRenderer(OffscreenRenderer&&) = delete;
  OffscreenRenderer& operator=(OffscreenRenderer&&) = delete;

  /// Renders the state in `d` (its kinematics must be current, as after mj_step or mj_forward)
  /// with the optional text panel into `out` (resized to width x height, rows top-down).
  /// Allocates nothing once `out` has its size.
  /// @throws RenderError on a model of another structure or an OpenGL error.
  void render(const mjModel* m, const mjData* d, const Overlay* overlay, Image& out);

  /// As above, returning a new image.
  Image render(const mjModel* m, const mjData* d, const Overlay* overlay = nullptr);

  /// As render(), but straight into `rgb` (width x height x 3 bytes) in OpenGL's row order,
  /// bottom-up: the video path hands the encoder's own buffer here, and ffmpeg flips the rows
  /// (VideoEncoder's bottom_up), so a frame is copied once, by glReadPixels, and never flipped.
  void renderBottomUp(const mjModel* m, const mjData* d, const Overlay* overlay, std::uint8_t* rgb);

  /// Unbinds the GL context from the calling thread, so the next render() may come from
  /// another one (renderer_startup.hpp builds renderers on a worker thread).
  void releaseContext();

  int width() const { return settings_.width; }
  int height() const { return settings_.height; }
  const RenderSettings& settings() const { return settings_; }

  /// Visual options (geom groups, visualisation flags) used for the next render. E.g.
  /// option().geomgroup[2] = 0 hides the geoms of group 2.
  mjvOption& option() { return option_; }
  /// The camera of the first (or only) view used for the next render (changing it moves it).
  mjvCamera& camera() { return views_.front().camera; }
  /// The abstract scene; its flags (mjtRndFlag) control shadows, reflections, wireframe, ...
  mjvScene& scene() { return scene_; }
  /// MuJoCo's GPU-side context, e.g. for extra mjr_* drawing in tests.
  const mjrContext& context() const { return context_; }
  /// Offscreen multisamples actually in use.
  int multisamples() const { return context_.offSamples; }

 private:
  // model structure the uploaded meshes/textures belong to
  struct ModelShape {
    int ngeom, nbody, nmesh, ntex, nmat, ncam, nu;
    bool operator==(const ModelShape& o) const;
  };
  static ModelShape shapeOf(const mjModel* m);

  RenderSettings settings_;
  std::unique_ptr<OsmesaContext> gl_;
  ModelShape shape_{};
  mjvScene scene_{};
  mjvOption option_{};
  struct View {
    mjvCamera camera{};
    int tracked_body = -1;  // body whose frame origin the free camera looks at; -1: none
  };
  std::vector<View> views_;  // left to right
  mjrContext context_{};
  bool context_made_ = false;
  bool scene_made_ = false;
  std::vector<std::uint8_t> bottom_up_;  // readPixels output before the row flip
};

}  // namespace aerobull::render
