// Narrow-phase intersection predicates between triangles and segments in 3D, with a distance
// tolerance. They are floating-point tests made robust by snapping plane distances within
// eps to zero (Moller 1997, "A fast triangle-triangle intersection test"), not exact
// predicates: contacts closer than eps count as intersections, and nothing farther than
// about eps is reported.
#pragma once

#include <Eigen/Core>

namespace aura {

// True if the closed triangles (a0, a1, a2) and (b0, b1, b2) share a point, up to eps
// (metres). Coplanar pairs (every vertex of one within eps of the other's plane) are tested
// in 2D for overlap or edge contact. Degenerate (zero-area) triangles return false.
bool TrianglesIntersect(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                        const Eigen::Vector3d& a2, const Eigen::Vector3d& b0,
                        const Eigen::Vector3d& b1, const Eigen::Vector3d& b2, double eps);

// True if the closed segment p-q touches the closed triangle (a, b, c), up to eps (metres);
// a segment lying in the triangle's plane is tested in 2D. A degenerate triangle returns
// false.
bool SegmentIntersectsTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& q,
                               const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                               const Eigen::Vector3d& c, double eps);

}  // namespace aura
