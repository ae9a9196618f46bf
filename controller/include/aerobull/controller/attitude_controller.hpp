// Low-level geometric attitude control (Lee et al. 2013; paper eq. torque).
#pragma once

#include <Eigen/Core>

#include "aerobull/controller/parameters.hpp"

namespace aerobull::controller {

/// Attitude error e_R = 1/2 (R*^T R - R^T R*)^v (body frame).
Eigen::Vector3d attitudeError(const Eigen::Matrix3d& R_WB, const Eigen::Matrix3d& R_WB_desired);
/// Angular-velocity error e_w = w - R^T R* w* [rad/s] (body frame).
Eigen::Vector3d angularVelocityError(const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& w_B,
                                     const Eigen::Matrix3d& R_WB_desired,
                                     const Eigen::Vector3d& w_desired);

/// Geometric attitude controller with integral action. Holds the integral e_I; no clocks.
class AttitudeController {
 public:
  struct Output {
    Eigen::Vector3d torque_B;  ///< Gamma_a* [N m], body frame, about O_B
    Eigen::Vector3d e_R, e_w, e_I;
  };

  explicit AttitudeController(const ControlGains& gains) : gains_(gains) {}

  /// Gamma* = -K_R e_R - K_w e_w - K_I e_I + w x I w + G_ang
  ///          - I (S(w) R^T R* w* - R^T R* dw*)                     (paper eq. torque)
  /// with e_I = int (e_w + c2 e_R) dt, integrated with forward Euler over dt_s >= 0 and each
  /// axis bounded so that |K_I e_I| <= integral_torque_limit_Nm (anti-windup by clamping).
  /// I_kgm2 = I(l) and G_ang = the angular part of gravityWrench_B at the current l.
  Output update(const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& w_B,
                const Eigen::Matrix3d& R_WB_desired, const Eigen::Vector3d& w_desired,
                const Eigen::Vector3d& dw_desired, const Eigen::Matrix3d& I_kgm2,
                const Eigen::Vector3d& G_ang_Nm, double dt_s);

  void reset() { e_I_.setZero(); }
  const Eigen::Vector3d& integralError() const { return e_I_; }
  /// Sets the integral e_I [rad] (a linearization perturbing a copy of the controller).
  void setIntegralError(const Eigen::Vector3d& e_I) { e_I_ = e_I; }

 private:
  ControlGains gains_;
  Eigen::Vector3d e_I_ = Eigen::Vector3d::Zero();
};

}  // namespace aerobull::controller
