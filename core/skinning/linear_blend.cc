#include "core/skinning/linear_blend.h"

namespace aura {

void SkinVertices(const SkinWeights& weights, const SkinningTransforms& world_from_rest,
                  const Vertices& rest, Vertices* out) {
  if (out->rows() != rest.rows()) out->resize(rest.rows(), 3);
  for (Eigen::Index v = 0; v < rest.rows(); ++v) {
    out->row(v) = SkinVertex(weights, world_from_rest, rest, v).transpose();
  }
}

}  // namespace aura
