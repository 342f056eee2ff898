// Synthetic inputs for the aura tests: closed surfaces with known geometry, tet shells built
// with TetGen directly, and a T-pose skeleton with canonical proportions.
#pragma once

#include <Eigen/Geometry>

#include "core/aura/aura_mesh.h"
#include "core/common/types.h"
#include "core/skeleton/skeleton.h"

namespace aura::testing {

// Icosphere of `radius` around `center`, `subdivisions` loop splits (0: icosahedron).
TriMesh Icosphere(double radius, int subdivisions,
                  const Eigen::Vector3d& center = Eigen::Vector3d::Zero());
// Capsule along X: cylinder x in [-half_length, half_length], hemispherical caps, `segments`
// around the axis; outward-oriented.
TriMesh Capsule(double radius, double half_length, int segments);
// The tet mesh between `inner` (its vertices first) and `outer`, as BuildTemplateAura would
// make it, via RunTetgen; hole at `inside`. Positive orientation, num_skin_vertices set.
AuraMesh ShellMesh(const TriMesh& inner, const TriMesh& outer, const Eigen::Vector3d& inside,
                   double radius_edge = 1.8);
// A T-pose skeleton, 1.75 m tall, left side at +X, facing +Z.
Skeleton TPoseSkeleton();

}  // namespace aura::testing
