#include "aerobull/controller/allocation.hpp"
#include "aerobull/controller/angles.hpp"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

namespace aerobull::controller {
namespace {

// Each round of the active set releases one rotor after fixing at least one; 3 x 8 rounds
// bound a solve that round-off could otherwise make cycle between equivalent sets.
constexpr int kMaxActiveSetRounds = 3 * kNumRotors;
// A bound rotor is released when the cost gradient pulls it inward by more than this fraction
// of |H^T w|: far above the pseudo-inverse's round-off (~1e-14), far below any useful gain.
constexpr double kKktRelativeTolerance = 1e-10;
// Relative singular-value cut-off of the pseudo-inverse: H has one exact zero singular value
// (row F2) and the masked matrices more; 1e-10 separates those from the physical ones
// (ratio of smallest to largest non-zero singular value of H is ~1e-2 over all alpha).
constexpr double kPinvRelativeThreshold = 1e-10;

using Vector8d = Eigen::Matrix<double, 8, 1>;

Vector8d pseudoInverseSolve(const AllocationMatrix& H, const Wrench& w) {
  // fixed-size SVD needs full U and V (thin ones assert); it does not touch the heap
  Eigen::JacobiSVD<AllocationMatrix, Eigen::ColPivHouseholderQRPreconditioner> svd(
      H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  svd.setThreshold(kPinvRelativeThreshold);
  return svd.solve(w);
}

}  // namespace

bool isBackRotor(int rotor_1based) {
  return rotor_1based == 3 || rotor_1based == 4 || rotor_1based == 5 || rotor_1based == 8;
}

double dragSign(int rotor_1based) { return rotor_1based % 2 == 0 ? 1.0 : -1.0; }

Eigen::Vector3d rotorPosition_B(const VehicleGeometry& geometry, int rotor_1based) {
  const bool plus_y =
      rotor_1based == 2 || rotor_1based == 7 || rotor_1based == 3 || rotor_1based == 8;
  const double x = isBackRotor(rotor_1based) ? -geometry.L_m : geometry.L_m;
  return {x, plus_y ? geometry.W_m : -geometry.W_m, 0.0};
}

Eigen::Vector3d rotorAxis_B(int rotor_1based, double tilt_rad) {
  if (!isBackRotor(rotor_1based)) return Eigen::Vector3d::UnitZ();
  return {std::sin(tilt_rad), 0.0, std::cos(tilt_rad)};
}

AllocationMatrix allocationMatrix(const VehicleGeometry& geometry, const RotorParams& rotor,
                                  double tilt_rad) {
  AllocationMatrix H;
  for (int i = 1; i <= kNumRotors; ++i) {
    const Eigen::Vector3d a = rotorAxis_B(i, tilt_rad);
    const Eigen::Vector3d p = rotorPosition_B(geometry, i);
    H.col(i - 1) << rotor.kt_N_s2 * a,
        rotor.kt_N_s2 * (p.cross(a) + dragSign(i) * rotor.kb_over_kt_m * a);
  }
  return H;
}

double desiredTilt_rad(const VehicleGeometry& geometry, double F1_N, double F3_N, double Gamma2_Nm,
                       bool* clamped) {
  // back rotors: vertical force (F3 L + Gamma2) / (2 L), horizontal force F1
  double alpha = kPi / 2.0 - std::atan2(F3_N * geometry.L_m + Gamma2_Nm, 2.0 * geometry.L_m * F1_N);
  if (alpha > kPi) alpha -= 2.0 * kPi;  // atan2 in (-pi, pi] puts alpha in [-pi/2, 3pi/2)
  const bool outside = alpha > kPi / 2.0 || alpha < -kPi / 2.0;
  if (clamped != nullptr) *clamped = outside;
  return std::clamp(alpha, -kPi / 2.0, kPi / 2.0);
}

AllocationResult allocate(const AllocationMatrix& H, const Wrench& wrench, double lambda_min,
                          double lambda_max) {
  AllocationResult result;
  result.lambda_unbounded_rad2_s2 = pseudoInverseSolve(H, wrench);
  std::array<RotorSaturation, kNumRotors>& bound = result.saturation;

  // feasible start: the unbounded solution projected into the box
  Vector8d lambda = result.lambda_unbounded_rad2_s2;
  for (int i = 0; i < kNumRotors; ++i) {
    bound[i] = RotorSaturation::kNone;
    if (lambda[i] <= lambda_min) {
      lambda[i] = lambda_min;
      bound[i] = RotorSaturation::kLow;
    } else if (lambda[i] >= lambda_max) {
      lambda[i] = lambda_max;
      bound[i] = RotorSaturation::kHigh;
    }
  }
  const double gradient_tol =
      kKktRelativeTolerance * ((H.transpose() * wrench).cwiseAbs().maxCoeff() + 1e-300);

  // bounded-variable least squares (Stark and Parker 1995), fixed size
  for (int round = 0; round < kMaxActiveSetRounds; ++round) {
    // move the free rotors toward their least-squares optimum, stopping at the first bound hit
    for (int step = 0; step < kNumRotors; ++step) {
      AllocationMatrix H_free = H;
      Vector8d lambda_fixed = lambda;
      for (int i = 0; i < kNumRotors; ++i) {
        if (bound[i] == RotorSaturation::kNone) {
          lambda_fixed[i] = 0.0;
        } else {
          H_free.col(i).setZero();
        }
      }
      Vector8d target = lambda_fixed + pseudoInverseSolve(H_free, wrench - H * lambda_fixed);
      double fraction = 1.0;
      int blocking = -1;
      for (int i = 0; i < kNumRotors; ++i) {
        if (bound[i] != RotorSaturation::kNone) continue;
        const double delta = target[i] - lambda[i];
        double f = 1.0;
        if (target[i] < lambda_min) f = (lambda_min - lambda[i]) / delta;
        if (target[i] > lambda_max) f = (lambda_max - lambda[i]) / delta;
        if (f < fraction) {
          fraction = f;
          blocking = i;
        }
      }
      lambda += fraction * (target - lambda);
      if (blocking < 0) break;
      // the rotor that stopped the step joins the bound set at the bound it reached
      const bool at_low = target[blocking] < lambda_min;
      lambda[blocking] = at_low ? lambda_min : lambda_max;
      bound[blocking] = at_low ? RotorSaturation::kLow : RotorSaturation::kHigh;
    }

    // optimality: free the bound rotor whose gradient most wants it inside, if any
    const Vector8d descent = H.transpose() * (wrench - H * lambda);
    int release = -1;
    double strongest = gradient_tol;
    for (int i = 0; i < kNumRotors; ++i) {
      const double inward = bound[i] == RotorSaturation::kLow    ? descent[i]
                            : bound[i] == RotorSaturation::kHigh ? -descent[i]
                                                                 : 0.0;
      if (inward > strongest) {
        strongest = inward;
        release = i;
      }
    }
    if (release < 0) break;
    bound[release] = RotorSaturation::kNone;
  }

  result.saturated_count = 0;
  for (int i = 0; i < kNumRotors; ++i) {
    lambda[i] = std::clamp(lambda[i], lambda_min, lambda_max);  // round-off only
    if (bound[i] != RotorSaturation::kNone) ++result.saturated_count;
  }
  result.lambda_rad2_s2 = lambda;
  result.wrench_residual = H * lambda - wrench;
  return result;
}

}  // namespace aerobull::controller
