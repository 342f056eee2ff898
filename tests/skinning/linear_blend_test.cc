#include "core/skinning/linear_blend.h"

#include <gtest/gtest.h>

namespace aura {
namespace {

TEST(SkinVertices, HalfWeightsAverageTheTwoRigidMotions) {
  SkinningTransforms m;
  for (auto& t : m) t = Eigen::Affine3d::Identity();
  m[1] = Eigen::Translation3d(0, 0, 2) * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY());
  SkinWeights w;
  w.Resize(2);
  w.joints.row(0) << 0, 1, 0, 0;
  w.weights.row(0) << 0.5, 0.5, 0, 0;
  w.joints.row(1) << 1, 0, 0, 0;
  w.weights.row(1) << 1, 0, 0, 0;
  Vertices rest(2, 3);
  rest << 1, 0, 0, 1, 0, 0;
  Vertices out;
  SkinVertices(w, m, rest, &out);
  // Joint 1 maps (1,0,0) to (0,0,-1) + (0,0,2) = (0,0,1); the blend is the midpoint.
  EXPECT_LT((out.row(0) - Eigen::RowVector3d(0.5, 0, 0.5)).norm(), 1e-12);
  EXPECT_LT((out.row(1) - Eigen::RowVector3d(0, 0, 1)).norm(), 1e-12);
}

}  // namespace
}  // namespace aura
