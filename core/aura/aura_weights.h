// Skinning weights of the aura mesh (paper eqs. 2-5), in the style of bounded biharmonic
// weights [Jacobson et al. 2011]: for every joint j that influences the skin,
//   minimise  w_j^T Q w_j,   Q = K M^-1 K   (FEM bi-Laplacian, eq. 2)
//   subject to w_j = skin weight of j on the inner boundary (eq. 3),
// with natural boundary conditions on the outer surface. Q is factorised once and each joint
// is one right-hand side. The solutions already sum to 1 (constants are in the kernel of K and
// the skin weights sum to 1), so eq. (5) holds before clamping. The bound 0 <= w <= 1 (eq. 4)
// is enforced afterwards by clamp-and-renormalise (with truncation to the 4 largest
// influences, as the runtime LBS needs), NOT by solving the full QP: biharmonic solutions
// overshoot only slightly (a few percent) near where the skin weights change fast, and the
// clamp changes the weights only there.
#pragma once

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "core/aura/aura_mesh.h"
#include "core/skinning/skin_weights.h"

namespace aura {

struct AuraWeightsReport {
  int num_joints_solved = 0;
  double max_overshoot = 0;  // largest |w - clamp(w, 0, 1)| before clamping
  double seconds = 0;
};

// V, T: the aura's rest geometry (T positive); the first num_skin_vertices rows of V are the
// skin, whose weights are `skin_weights` (one row per skin vertex). Returns one row per vertex
// of V: at most 4 influences, each in [0, 1], summing to 1, sorted; rows of skin vertices are
// copied from `skin_weights` exactly. INVALID_ARGUMENT for a skin weight count that does not
// match or a non-positive tet; INTERNAL when the bi-Laplacian cannot be factorised.
absl::StatusOr<SkinWeights> ComputeAuraWeights(const Vertices& V, const Tetrahedra& T,
                                               int num_skin_vertices,
                                               const SkinWeights& skin_weights,
                                               AuraWeightsReport* report = nullptr);

// Fills aura->weights (ComputeAuraWeights), aura->vertex_part and aura->tet_part
// (body_parts.h) from the skin's weights; V, T and num_skin_vertices must be set. Fails as
// ComputeAuraWeights.
absl::Status AttachAuraSkinning(const SkinWeights& skin_weights, AuraMesh* aura,
                                AuraWeightsReport* report = nullptr);

}  // namespace aura
