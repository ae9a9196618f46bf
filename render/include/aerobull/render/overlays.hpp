// What a viewer of a pushing video needs besides the picture: a text panel (sim time, phase,
// delta_p, plate position, pushing force), contact-force arrows and optional rotor-thrust arrows.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <cstddef>
#include <string>
#include <string_view>

namespace aerobull::render {

/// One labelled number of the text panel, e.g. {"force", 13.2, "N", 1}.
struct OverlayValue {
  const char* label = "";  ///< shown in the left column; must outlive the render call
  double value = 0.0;      ///< NaN is shown as "--" (no data, e.g. no contact yet)
  const char* unit = "";   ///< appended after the value, e.g. "m", "N"
  int decimals = 3;        ///< digits after the decimal point
};

/// The text panel drawn in the top-left corner of each frame. Fixed capacity and no owned
/// strings, so the runner can fill one per control step without allocating; the simulation time
/// is taken from mjData.time by the renderer and always shown first.
struct Overlay {
  static constexpr std::size_t kMaxValues = 8;

  std::string_view phase;  ///< scenario phase name; empty: no phase line. Must outlive the call.
  std::array<OverlayValue, kMaxValues> values{};
  std::size_t count = 0;  ///< values in use

  /// Appends a value.
  /// @throws std::length_error beyond kMaxValues values.
  Overlay& add(const char* label, double value, const char* unit, int decimals = 3);
};

/// The panel the pushing scenarios show: phase, delta_p [m], plate position l [m] and the EE
/// pushing (normal contact) force [N].
Overlay makeScenarioOverlay(std::string_view phase, double delta_p_m, double plate_position_m,
                            double pushing_force_N);

/// Text of the panel as mjr_overlay takes it: newline-separated labels and values, first line
/// "time" with sim_time_s. Writes NUL-terminated strings, truncated to the buffer sizes.
void formatOverlay(const Overlay& overlay, double sim_time_s, char* labels, std::size_t labels_size,
                   char* values, std::size_t values_size);

/// Draws the panel into the current buffer of `con` (after mjr_render, before readPixels).
void drawOverlay(const Overlay& overlay, double sim_time_s, const mjrRect& viewport,
                 const mjrContext& con);

/// Sets the size of MuJoCo's contact-force arrows (mjVIS_CONTACTFORCE). MuJoCo draws
/// |F| * vis.map.force / stat.meanmass metres long and vis.scale.forcewidth * stat.meansize
/// wide, both relative to the model's own statistics; this sets them in physical units. Call
/// once on the loaded model, before it is shared with other threads. E.g. 0.02 m/N draws the
/// paper's 13 N push as a 26 cm arrow.
void setContactForceArrowScale(mjModel* m, double arrow_m_per_N, double arrow_width_m = 0.015);

/// Rotor thrust arrows drawn as extra geoms in the scene.
struct ThrustArrowSettings {
  /// Actuators whose name starts with this and that act on a site (rotor1..rotor8) get an arrow.
  std::string actuator_prefix = "rotor";
  /// Arrow length per newton of thrust [m/N]: a rotor near hover (~3.8 N for 3.12 kg on 8
  /// rotors) gets a 19 cm arrow.
  double arrow_m_per_N = 0.05;
  double arrow_width_m = 0.012;  ///< shaft width [m]
  /// Orange. Opaque on purpose: transparent geoms are depth-sorted by a distance MuJoCo only
  /// computes for its own geoms.
  std::array<float, 4> rgba{1.0F, 0.55F, 0.0F, 1.0F};
};

/// Contact-force arrows in physical units, drawn by addContactForceArrows instead of MuJoCo's
/// (whose length and width follow the model's mean mass and size, not newtons).
struct ContactArrowSettings {
  /// Arrow length per newton of normal force [m/N]: the paper's 13 N push is a 39 cm arrow,
  /// long enough to stick out behind the vehicle, whose EE arm runs through its body.
  double arrow_m_per_N = 0.03;
  double arrow_width_m = 0.03;  ///< shaft width [m]
  double min_force_N = 0.5;     ///< contacts pushing less than this get no arrow
  bool label = true;            ///< the force beside the arrow, e.g. "13.2 N"
  std::array<float, 4> rgba{0.9F, 0.1F, 0.1F, 1.0F};  ///< red, opaque (see ThrustArrowSettings)
};

/// Appends one arrow per active contact whose normal force is at least min_force_N: the force
/// on the contact's second geom (the wall for the EE tip, the floor for a foot), drawn with its
/// head on the contact point, labelled with its magnitude. Call after mjv_updateScene.
/// @return the number of arrows added.
int addContactForceArrows(const mjModel* m, const mjData* d, const ContactArrowSettings& settings,
                          mjvScene* scn);

/// Appends one arrow per matching site actuator to `scn`: from the site along the site-frame
/// direction gear[0..2], length actuator_force * arrow_m_per_N. Arrows that would overflow
/// scn.maxgeom are dropped (as MuJoCo does with its own geoms). Call after mjv_updateScene.
/// @return the number of arrows added.
int addThrustArrows(const mjModel* m, const mjData* d, const ThrustArrowSettings& settings,
                    mjvScene* scn);

}  // namespace aerobull::render
