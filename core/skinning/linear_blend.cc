#include "core/skinning/linear_blend.h"

namespace aura {

void SkinVertices(const SkinWeights& weights, const SkinningTransforms& world_from_rest,
                  const Vertices& rest, Vertices* out) {
  if (out->rows() != rest.rows()) out->resize(rest.rows(), 3);
  for (Eigen::Index v = 0; v < rest.rows(); ++v) {
    const Eigen::Vector3d x = rest.row(v).transpose();
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int k = 0; k < SkinWeights::kMaxInfluences; ++k) {
      const double w = weights.weights(v, k);
      if (w == 0) break;  // Sorted decreasing: the rest are zero too.
      sum += w * (world_from_rest[weights.joints(v, k)] * x);
    }
    out->row(v) = sum.transpose();
  }
}

}  // namespace aura
