// Skin face -> aura tet: the inner boundary of an aura mesh is exactly the skin (aura_mesh.h),
// so every skin triangle is one face of exactly one aura tet. A point on the skin, or just off
// it, can then be named the way interaction points are, as (tet, barycentric) in the aura
// (paper eqs. 6-7), and so moves with the skinned aura of whichever character of the family is
// posed. Contact pickers and the run-time penetration guard both use it.
//
// Units: metres.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "core/aura/aura_mesh.h"
#include "core/common/types.h"

namespace aura {

struct SkinFaceTet {
  int tet = -1;                 // row of aura.T whose face this skin face is
  int apex = -1;                // corner (0..3) of that tet not on the face
  std::array<int, 3> corner{};  // corner[k]: the tet corner holding face vertex k
};

// One entry per skin face (rows of skin.F). `aura` must be the aura of `skin` (or of any member
// of its family: only T, num_skin_vertices and pruned_tets are read). Asserts that every face
// is found, unless the aura was pruned (aura_prune.h): a face of a pruned gap has tet -1.
std::vector<SkinFaceTet> SkinFaceTets(const AuraMesh& aura, const TriMesh& skin);

// A point of the aura: tet (row of aura.T) and barycentric coordinates in the order of its row.
struct AuraPoint {
  int tet = -1;
  Eigen::Vector4d barycentric = Eigen::Vector4d::Zero();
};

// The point with barycentric coordinates `face_barycentric` on the skin face of `face_tet`,
// lifted lift_m off the skin: weight lift_m / d on the tet's apex (d the apex's rest distance
// from the skin, aura.rest_signed_distance), at most 0.9; lift_m = 0 lies on the skin. Tet -1
// for a face that bounds no tet (a pruned gap).
AuraPoint AuraPointOnSkinFace(const AuraMesh& aura, const SkinFaceTet& face_tet,
                              const Eigen::Vector3d& face_barycentric, double lift_m);

}  // namespace aura
