// Tiny hand-built characters for the collision tests: known geometry, so the expected
// interaction points can be worked out by hand. They do not depend on the body model.
//
// Test skeleton: pelvis at the origin, every other joint 0.1 m above its parent, except the
// left wrist at (0.9, 0, 0) and left middle1 at (1.1, 0, 0) so the left-hand bone runs along
// +X (a hand box can sit at x = 1 with its own, distant, cylinder).
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <vector>

#include "core/character/character_model.h"

namespace aura::testing_collision {

Skeleton TestSkeleton();

// A character from an aura (V: rest, character frame; rows [0, num_skin) are the skin), its
// rest signed distances and one joint per vertex (rigid skinning, weight 1). Fills what the
// collision stage reads: skeleton, skin, weights, parts, cylinders (margin 0.02 m).
CharacterModel MakeCharacter(Vertices V, std::vector<Eigen::Vector4i> tets, int num_skin,
                             Eigen::VectorXd sd, const std::vector<int>& joint_of_vertex);

// An axis-aligned cube skin of half-size `half_size_m` around `center` (character frame),
// rigidly skinned to `joint`, with an aura "hat": the box between its top face (y = center.y
// + half) and the same square raised by `aura_thickness_m`, split into 6 tets (Kuhn split
// along the diagonal from the (-x, skin, -z) to the (+x, outer, +z) corner).
struct TestBox {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double half_size_m = 0.1;
  double aura_thickness_m = 0.1;
  int joint = 0;  // kPelvis
};

// Skin vertices of box b are rows [8b, 8b + 8), corner (i, j, k) in {0,1}^3 (bits: +x, +y,
// +z) at row 8b + i + 2j + 4k; then each box's 4 outer vertices. rest_signed_distance is 0 on
// the skin and aura_thickness_m on the outer vertices; parts and cylinders (margin 0.02 m,
// rest pose only) come from the production code (VertexParts, TetParts,
// ComputePartCylinders). The skin has no triangles: the collision stage never reads them.
CharacterModel MakeBoxCharacter(const std::vector<TestBox>& boxes);

// The six Kuhn tets of the hex with corners c[i + 2j + 4k], each positively oriented.
std::vector<Eigen::Vector4i> KuhnTets(const std::array<int, 8>& c, const Vertices& V);

// A larger case for timing and allocation tests: a skin sheet of (n+1)^2 vertices on y = 0,
// x, z in [0, n h], with an aura of `layers` hex layers above it (6 n^2 layers tets), all
// skinned to the pelvis. Signed distance = height above the sheet.
CharacterModel MakeSlabCharacter(int n, int layers, double spacing_m);

}  // namespace aura::testing_collision
