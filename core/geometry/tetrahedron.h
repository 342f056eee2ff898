// Single-tetrahedron measures for the aura mesh: orientation (inversion checks after
// deformation), barycentric coordinates (the point correspondence of paper section 4:
// same tetrahedron, same barycentric weights on another character) and element quality.
#pragma once

#include <Eigen/Core>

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
