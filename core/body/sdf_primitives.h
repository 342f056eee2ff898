// Signed-distance primitives and blends the implicit body is made of (after Inigo Quilez's
// exact/bounded distance functions). Units metres; negative inside.
#pragma once

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

namespace aura::sdf {

// Cone with spherical caps from a (radius ra) to b (radius rb); exact. Needs |ra - rb| < |b - a|.
double RoundCone(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                 double ra, double rb);

// Ellipsoid with semi-axes r along the rows of `axes` (orthonormal, local-from-world),
// centred at c. A distance bound, exact on the axes.
double Ellipsoid(const Eigen::Vector3d& p, const Eigen::Vector3d& c, const Eigen::Matrix3d& axes,
                 const Eigen::Vector3d& r);

// Box of half extents h (including the rounding radius `round` <= min(h)), local frame rows
// `axes`, centred at c; exact.
double RoundBox(const Eigen::Vector3d& p, const Eigen::Vector3d& c, const Eigen::Matrix3d& axes,
                const Eigen::Vector3d& h, double round);

// Polynomial smooth minimum with blend radius k (metres): equals min(a, b) when
// |a - b| >= k, and is at most k / 4 below it. k = 0 gives min.
inline double SmoothMin(double a, double b, double k) {
  if (k <= 0) return std::min(a, b);
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - h * h * k * 0.25;
}

}  // namespace aura::sdf
