// Linear blend skinning, paper eq. (1): x(q) = sum_i w_i T_i(q) T_i(0)^-1 x(0).
#pragma once

#include "core/common/types.h"
#include "core/skeleton/skeleton.h"
#include "core/skinning/skin_weights.h"

namespace aura {

// Paper eq. (1) for row v of `rest` (metres, character frame): its world position.
inline Eigen::Vector3d SkinVertex(const SkinWeights& weights,
                                  const SkinningTransforms& world_from_rest, const Vertices& rest,
                                  Eigen::Index v) {
  const Eigen::Vector3d x = rest.row(v).transpose();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int k = 0; k < SkinWeights::kMaxInfluences; ++k) {
    const double w = weights.weights(v, k);
    if (w == 0) break;  // sorted decreasing: the rest are zero too
    sum.noalias() += w * (world_from_rest[weights.joints(v, k)] * x);
  }
  return sum;
}

// rest: #V x 3 rest positions, metres, character frame. out: #V x 3 world positions; resized
// only if its size differs (so a reused buffer makes this allocation-free).
void SkinVertices(const SkinWeights& weights, const SkinningTransforms& world_from_rest,
                  const Vertices& rest, Vertices* out);

}  // namespace aura
