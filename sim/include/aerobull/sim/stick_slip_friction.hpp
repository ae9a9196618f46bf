// Stick-slip at the EE tip: a static friction coefficient while the tip sticks to the wall and a
// lower kinetic one once it slides. MuJoCo 2.2 has one coefficient per contact pair; this model
// chooses it before each physics step from the tip's sliding speed, with hysteresis: stuck ->
// sliding when the tangential speed exceeds slip_speed, sliding -> stuck when it falls below
// stick_speed. The paper's tip is "a high static friction material", so mu_s > mu_k is the
// property it was chosen for; the stuck state of MuJoCo's soft contact creeps at well below
// slip_speed under a load inside the static cone.
#pragma once

#include <mujoco/mujoco.h>

#include <vector>

namespace aerobull::sim {

struct StickSlipParams {
  /// Off (shipped): the pair's one coefficient from the scene (or ModelOptions::ee_friction).
  bool enabled = false;
  /// Static coefficient [-]. Assumed 1.2 (rubber on painted wood, 1.0-1.5); bounds [0.5, 2.0].
  double static_coefficient = 1.2;
  /// Kinetic coefficient [-]. Assumed 0.8 (rubber: kinetic 0.6-0.8 of static); bounds
  /// [0.3, static]. Below 0.5 the 30 g plunger chatters (MODEL_CARD, "Compliant end-effector").
  double kinetic_coefficient = 0.8;
  /// Tangential speed above which a stuck tip counts as sliding [m/s]. Assumed 5 mm/s: above
  /// the soft contact's creep (< 1 mm/s at 13 N), below any deliberate motion.
  double slip_speed_m_s = 0.005;
  /// Tangential speed below which a sliding tip sticks again [m/s]. Assumed 1 mm/s.
  double stick_speed_m_s = 0.001;
};

/// The tip's friction state and the contact pairs it writes. No allocation after configure().
class StickSlipFriction {
 public:
  /// Finds the contact pairs between `tip_geom` and `wall_geom` (throws SimulationError if there
  /// is none) and checks the parameters (std::invalid_argument: kinetic > static, negative or
  /// non-finite values, stick_speed > slip_speed).
  void configure(const mjModel* m, int tip_geom, int wall_geom, const StickSlipParams& params);

  /// Back to stuck.
  void reset() { sliding_ = false; }

  /// Before a physics step: reads the tip's velocity relative to the (static) wall in `d` and
  /// whether it touches, updates the state and writes the coefficient into the pairs of `m`.
  void update(mjModel* m, const mjData* d);

  bool sliding() const { return sliding_; }
  double coefficient() const {
    return sliding_ ? params_.kinetic_coefficient : params_.static_coefficient;
  }
  /// Tangential speed of the tip over the wall at the last update [m/s].
  double slipSpeed_m_s() const { return slip_speed_m_s_; }

 private:
  StickSlipParams params_;
  int tip_geom_ = -1;
  int wall_geom_ = -1;
  std::vector<int> pairs_;
  bool sliding_ = false;
  double slip_speed_m_s_ = 0.0;
};

}  // namespace aerobull::sim
