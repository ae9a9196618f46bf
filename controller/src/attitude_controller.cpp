#include "aerobull/controller/attitude_controller.hpp"

#include <Eigen/Geometry>
#include <algorithm>

#include "aerobull/controller/frames.hpp"

namespace aerobull::controller {

Eigen::Vector3d attitudeError(const Eigen::Matrix3d& R_WB, const Eigen::Matrix3d& R_WB_desired) {
  return 0.5 * vee(R_WB_desired.transpose() * R_WB - R_WB.transpose() * R_WB_desired);
}

Eigen::Vector3d angularVelocityError(const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& w_B,
                                     const Eigen::Matrix3d& R_WB_desired,
                                     const Eigen::Vector3d& w_desired) {
  return w_B - R_WB.transpose() * R_WB_desired * w_desired;
}

AttitudeController::Output AttitudeController::update(
    const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& w_B, const Eigen::Matrix3d& R_WB_desired,
    const Eigen::Vector3d& w_desired, const Eigen::Vector3d& dw_desired,
    const Eigen::Matrix3d& I_kgm2, const Eigen::Vector3d& G_ang_Nm, double dt_s) {
  Output out;
  out.e_R = attitudeError(R_WB, R_WB_desired);
  out.e_w = angularVelocityError(R_WB, w_B, R_WB_desired, w_desired);

  // integral with anti-windup: clamp each axis so that |K_I e_I| stays within the torque limit
  e_I_ += std::max(dt_s, 0.0) * (out.e_w + gains_.c2_1_s * out.e_R);
  for (int i = 0; i < 3; ++i) {
    if (gains_.KI_Nm_per_rad[i] > 0.0) {
      const double bound = gains_.integral_torque_limit_Nm / gains_.KI_Nm_per_rad[i];
      e_I_[i] = std::clamp(e_I_[i], -bound, bound);
    } else {
      e_I_[i] = 0.0;  // an axis without integral gain must not store a state it never uses
    }
  }
  out.e_I = e_I_;

  // feed-forward: gyroscopic term, gravity torque of the displaced CoM, desired-rate tracking
  const Eigen::Matrix3d R_rel = R_WB.transpose() * R_WB_desired;
  const Eigen::Vector3d tracking = I_kgm2 * (skew(w_B) * R_rel * w_desired - R_rel * dw_desired);
  out.torque_B = -gains_.KR_Nm.cwiseProduct(out.e_R) - gains_.Kw_Nm_s.cwiseProduct(out.e_w) -
                 gains_.KI_Nm_per_rad.cwiseProduct(e_I_) + w_B.cross(I_kgm2 * w_B) + G_ang_Nm -
                 tracking;
  return out;
}

}  // namespace aerobull::controller
