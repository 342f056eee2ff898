// SO(3) helpers for the IK: hat map, exponential and logarithm as rotation vectors, and the
// inverse right Jacobian. Header-only, allocation-free, double precision.
//
// Rotation vector convention: w = angle * unit_axis, angle in radians in [0, pi].
// Right perturbation (used by the solver, see ik_variables.h): R <- R Exp(delta), and
// Log(A^T R Exp(delta)) = Log(A^T R) + Jr^-1(Log(A^T R)) delta + O(|delta|^2).
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace aura::ik {

// [v]_x, so that Skew(v) * u == v.cross(u).
inline Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

// Unit quaternion of the rotation vector w (exact, with a Taylor branch near zero).
inline Eigen::Quaterniond ExpQuaternion(const Eigen::Vector3d& w) {
  const double angle = w.norm();
  const double half = 0.5 * angle;
  // sin(half)/angle, with its series 1/2 - angle^2/48 near zero.
  const double k = angle < 1e-8 ? 0.5 - angle * angle / 48.0 : std::sin(half) / angle;
  return Eigen::Quaterniond(std::cos(half), k * w.x(), k * w.y(), k * w.z());
}

// Rotation vector of a (not necessarily normalised) quaternion, angle in [0, pi].
inline Eigen::Vector3d LogQuaternion(const Eigen::Quaterniond& q_in) {
  Eigen::Quaterniond q = q_in.normalized();
  if (q.w() < 0) q.coeffs() = -q.coeffs();  // q and -q are the same rotation
  const Eigen::Vector3d v = q.vec();
  const double s = v.norm();
  // angle = 2 atan2(s, w); angle / s -> 2 / w as s -> 0.
  const double k = s < 1e-12 ? 2.0 / q.w() : 2.0 * std::atan2(s, q.w()) / s;
  return k * v;
}

// Jr^-1(theta) = I + [theta]/2 + (1/t^2 - (1 + cos t) / (2 t sin t)) [theta]^2, t = |theta|,
// evaluated as 1/t^2 - cot(t/2) / (2t), which stays finite up to t = pi (where the logarithm
// itself jumps to the antipodal branch).
inline Eigen::Matrix3d RightJacobianInverse(const Eigen::Vector3d& theta) {
  const double t2 = theta.squaredNorm();
  const Eigen::Matrix3d S = Skew(theta);
  double c;
  if (t2 < 1e-8) {
    c = 1.0 / 12.0 + t2 / 720.0;
  } else {
    const double t = std::sqrt(t2);
    c = 1.0 / t2 - std::cos(0.5 * t) / (2.0 * t * std::sin(0.5 * t));
  }
  return Eigen::Matrix3d::Identity() + 0.5 * S + c * S * S;
}

}  // namespace aura::ik
