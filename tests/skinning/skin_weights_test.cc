#include "core/skinning/skin_weights.h"

#include <gtest/gtest.h>

#include "core/skeleton/joints.h"

namespace aura {
namespace {

TEST(SparsifyWeights, KeepsFourLargestRenormalisedAndSorted) {
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(2, kNumJoints);
  dense.row(0).head(6) << 0.05, 0.3, 0.1, 0.4, 0.1, 0.05;
  dense(1, 7) = 1.0;
  const SkinWeights w = SparsifyWeights(dense);
  EXPECT_EQ(ValidateSkinWeights(w), "");
  EXPECT_EQ(w.joints(0, 0), 3);
  EXPECT_EQ(w.joints(0, 1), 1);
  EXPECT_NEAR(w.weights(0, 0), 0.4 / 0.9, 1e-12);
  EXPECT_EQ(w.DominantJoint(1), 7);
  EXPECT_DOUBLE_EQ(w.weights(1, 0), 1.0);
  EXPECT_DOUBLE_EQ(w.weights(1, 1), 0.0);
}

TEST(ValidateSkinWeights, NamesTheBrokenVertex) {
  SkinWeights w;
  w.Resize(3);
  w.weights.col(0).setOnes();
  w.weights(2, 0) = 0.5;
  EXPECT_NE(ValidateSkinWeights(w).find("vertex 2"), std::string::npos);
}

}  // namespace
}  // namespace aura
