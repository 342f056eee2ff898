// Single-tetrahedron measures for the aura mesh: orientation (inversion checks after
// deformation), barycentric coordinates (the point correspondence of paper section 4:
// same tetrahedron, same barycentric weights on another character) and element quality.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "core/common/types.h"

namespace aura {

// Points in metres, any common frame.

// dot(b - a, cross(c - a, d - a)) / 6, cubic metres: positive for the engine's orientation
// convention (core/common/types.h), negative for an inverted element.
double SignedVolume(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                    const Eigen::Vector3d& c, const Eigen::Vector3d& d);

// Weights (wa, wb, wc, wd), summing to 1, with p = wa a + wb b + wc c + wd d; each is the
// signed volume of the tetrahedron with that vertex replaced by p, over the full volume, so
// the result does not depend on orientation. Non-finite for a zero-volume tetrahedron.
Eigen::Vector4d Barycentric(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                            const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                            const Eigen::Vector3d& d);

// True if every weight is >= -eps (eps dimensionless; 0 for the closed tetrahedron, a small
// positive value to accept points on shared faces from both sides).
bool ContainsPoint(const Eigen::Vector4d& barycentric, double eps);

// ContainsPoint(Barycentric(p, a, b, c, d), eps) for the narrow phase's inner loop, where one
// tet meets many points: the tet's volume is computed once, each test stops at the first
// coordinate below -eps (most rejections cost one or two triple products), and it is inline.
// The same answer as Barycentric + ContainsPoint up to rounding at the tolerance itself; a
// degenerate (zero-volume) tetrahedron holds no point.
class TetrahedronLocator {
 public:
  TetrahedronLocator(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                     const Eigen::Vector3d& d, double eps)
      : a_(a), b_(b), c_(c), d_(d) {
    const double volume6 = (b - a).dot((c - a).cross(d - a));
    valid_ = volume6 != 0 && std::isfinite(volume6);
    sign_ = volume6 > 0 ? 1.0 : -1.0;
    bound_ = -eps * std::abs(volume6);
    inv_volume6_ = 1.0 / volume6;
  }

  // True if p is inside (every coordinate >= -eps); then `barycentric` gets the coordinates
  // (sum 1, order a, b, c, d), otherwise it is left as it was.
  bool Locate(const Eigen::Vector3d& p, Eigen::Vector4d* barycentric) const {
    if (!valid_) return false;
    // Six times the signed volumes of the tets with one vertex replaced by p, vertices taken
    // relative to p; over six times the full volume they are Barycentric's coordinates.
    const Eigen::Vector3d A = a_ - p, B = b_ - p, C = c_ - p, D = d_ - p;
    const Eigen::Vector3d cd = C.cross(D);
    const double sa = B.dot(cd);
    if (!(sign_ * sa >= bound_)) return false;
    const double sb = -A.dot(cd);
    if (!(sign_ * sb >= bound_)) return false;
    const double sc = A.dot(B.cross(D));
    if (!(sign_ * sc >= bound_)) return false;
    const double sd = -A.dot(B.cross(C));
    if (!(sign_ * sd >= bound_)) return false;
    *barycentric = Eigen::Vector4d(sa, sb, sc, sd) * inv_volume6_;
    return true;
  }

 private:
  Eigen::Vector3d a_, b_, c_, d_;
  double sign_ = 1, bound_ = 0, inv_volume6_ = 0;
  bool valid_ = false;
};

// For each of num_vertices vertices, the rows of T that use it, in increasing order.
std::vector<std::vector<int>> TetsAroundVertices(const Tetrahedra& T, int num_vertices);

// Smallest SignedVolume over the tetrahedra T of vertices V (cubic metres): <= 0 means some
// element is degenerate or inverted. +infinity for no tetrahedra.
double MinSignedVolume(const Vertices& V, const Tetrahedra& T);

// Circumradius over shortest edge length (dimensionless): sqrt(6)/4 ~ 0.612 for the regular
// tetrahedron (the minimum), large for slivers and needles; TetGen's -q bound uses the same
// measure. +infinity for a degenerate (coplanar) tetrahedron.
double RadiusEdgeRatio(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                       const Eigen::Vector3d& c, const Eigen::Vector3d& d);

// Smallest of the six interior dihedral angles, degrees: 70.53 for the regular tetrahedron,
// near 0 for slivers (which radius-edge ratio alone can miss). 0 for a degenerate one.
double MinDihedralAngleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                           const Eigen::Vector3d& c, const Eigen::Vector3d& d);

}  // namespace aura
