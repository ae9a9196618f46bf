// Vehicle and controller parameters as plain structs. The defaults are the paper's values;
// models/MODEL_CARD.md lists each with its source.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace aerobull::controller {

/// Standard gravity [m/s^2], a magnitude. Gravity acts along -z of the z-up world frame.
/// The paper writes g = -9.81 in G(l) but "+ m g e3" with a positive g in the impedance law;
/// only the positive-magnitude reading hovers, so this code uses g > 0 everywhere and writes
/// the gravity acceleration as -g e3.
inline constexpr double kGravity_m_s2 = 9.81;

/// Geometry of the H-shaped coaxial octocopter (paper Table "Physical Properties"), body frame
/// B: origin O_B at the centre of geometry, x_B toward the wall, z_B up.
struct VehicleGeometry {
  double L_m = 0.138;   ///< |x| of every rotor centre [m]
  double W_m = 0.225;   ///< |y| of every rotor centre [m]
  double L0_m = 0.180;  ///< guiding-frame length beyond the front rotors [m]; EE tip at x = L + L0
  double lS_m = 0.200;  ///< shifting-mass plate length along x_B [m]

  /// Upper end of the plate's travel, l in [0, L + L0 - l_S/2] [m] (paper, system design).
  double plateTravelMax_m() const { return L_m + L0_m - 0.5 * lS_m; }
  /// x_B of the end-effector tip [m].
  double eeTipX_m() const { return L_m + L0_m; }
};

/// Masses [kg] (paper Table "Physical Properties").
struct VehicleMass {
  double m_kg = 3.12;   ///< total mass, plate included
  double mS_kg = 0.90;  ///< shifting-mass plate
};

/// Inertia about the CoM in B as the paper's CAD regression in the plate position l:
/// I = diag(Ixx, ayy l^2 + byy, azz l^2 + bzz) [kg m^2] (paper eq. inertia).
struct InertiaRegression {
  double Ixx_kgm2 = 0.0444;
  double ayy_kg = 0.49;
  double byy_kgm2 = 0.0538;
  double azz_kg = 0.52;
  double bzz_kgm2 = 0.0795;
};

/// Rotor aerodynamics: thrust T = k_t Omega^2, drag torque tau_i = (-1)^i k_b Omega^2.
struct RotorParams {
  double kt_N_s2 = 1.156e-5;       ///< thrust coefficient [N/(rad/s)^2] (paper, test stand)
  double kb_over_kt_m = 0.0277;    ///< k_b / k_t [m] (paper)
  double hover_speed_ratio = 0.5;  ///< Omega_hover / Omega_max (paper: "approx. 0.5")
  /// Lowest commanded speed as a fraction of Omega_max; 0 lets a rotor stop. Assumed 0: the
  /// paper states no idle speed, and the allocation treats it as the lower box bound.
  double min_speed_ratio = 0.0;
};

/// Omega_max [rad/s] derived from the paper's hover ratio: eight rotors carry m g at
/// Omega_hover = hover_speed_ratio * Omega_max, so Omega_max = sqrt(m g / (8 k_t)) / ratio.
/// With the paper's numbers: Omega_hover = 575 rad/s, Omega_max = 1151 rad/s (~11 000 rpm).
inline double maxRotorSpeed_rad_s(const VehicleMass& mass, const RotorParams& rotor) {
  return std::sqrt(mass.m_kg * kGravity_m_s2 / (8.0 * rotor.kt_N_s2)) / rotor.hover_speed_ratio;
}

/// Gains of the paper's Table "Control Parameters". K and D act in the world frame on O_B;
/// K_R, K_w, K_I in the body frame. Names carry the gain's unit, output unit over error unit:
/// K_N_m is N per m of position error, D_N_s_m N s per m, KR_Nm N m per rad of e_R (whose
/// entries are small-angle radians), Kw_Nm_s N m s per rad, KI_Nm_per_rad N m per rad of the
/// integral e_I = int(e_w + c2 e_R) dt, which is in rad.
struct ControlGains {
  Eigen::Vector3d K_N_m{22.0, 22.0, 80.0};        ///< impedance stiffness [N/m]
  Eigen::Vector3d D_N_s_m{10.0, 10.0, 45.0};      ///< impedance damping [N s/m]
  Eigen::Vector3d KR_Nm{5.0, 5.0, 3.0};           ///< attitude gain on e_R [N m]
  Eigen::Vector3d Kw_Nm_s{1.0, 1.4, 0.25};        ///< angular-rate gain on e_w [N m s/rad]
  Eigen::Vector3d KI_Nm_per_rad{0.0, 3.25, 0.5};  ///< integral gain on e_I [N m/rad]
  double c2_1_s = 0.8;                            ///< weight of e_R in the integral [1/s]
  /// Anti-windup: each axis of the integral term K_I e_I is bounded to this torque [N m].
  /// Chosen as 1.0 N m, about 60 % of the largest gravity torque the plate makes at
  /// l_max = 0.18 m (m_S g l_max = 1.59 N m), which the feed-forward G_ang already cancels: the
  /// integral only has to absorb model error, and a bound this size keeps a pitch integral that
  /// winds up against the wall from taking more than ~12 % of the front rotors' pitch authority.
  double integral_torque_limit_Nm = 1.0;
};

/// Everything the controller needs to know about the vehicle.
struct VehicleParams {
  VehicleGeometry geometry;
  VehicleMass mass;
  InertiaRegression inertia;
  RotorParams rotor;
  /// Plate limit configured in the experiments [m] (paper: l_max = 0.18 m << (m/m_S) L).
  double plate_limit_m = 0.18;

  double maxRotorSpeed_rad_s() const { return controller::maxRotorSpeed_rad_s(mass, rotor); }
};

/// All controller parameters: the vehicle model it uses and its gains.
struct ControllerParams {
  VehicleParams vehicle;
  ControlGains gains;
};

}  // namespace aerobull::controller
