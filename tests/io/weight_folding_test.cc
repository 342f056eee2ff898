#include "core/io/weight_folding.h"

#include <gtest/gtest.h>

#include "core/skeleton/joints.h"

namespace aura {
namespace {

// Source rig: 0 root (unmapped) > 1 hips (pelvis) > 2 thigh (left_hip) > 3 thigh_twist
// (unmapped) > 4 shin (left_knee) > 5 toe (unmapped); 6 prop, a second root (unmapped).
const std::vector<int> kParents = {-1, 0, 1, 2, 3, 4, -1};
const std::vector<int> kCanonical = {-1, kPelvis, kLeftHip, -1, kLeftKnee, -1, -1};

TEST(WeightFolding, UnmappedJointsGoToNearestMappedAncestorElsePelvis) {
  const std::vector<int> target = FoldTargets(kParents, kCanonical);
  EXPECT_EQ(target, (std::vector<int>{kPelvis, kPelvis, kLeftHip, kLeftHip, kLeftKnee, kLeftKnee,
                                      kPelvis}));
}

TEST(WeightFolding, KnownAnswerTwoVertices) {
  Eigen::MatrixXi J(2, 4);
  Eigen::MatrixXd W(2, 4);
  // Vertex 0: 0.5 thigh + 0.3 twist + 0.2 shin -> 0.8 left_hip, 0.2 left_knee.
  J.row(0) << 2, 3, 4, 0;
  W.row(0) << 0.5, 0.3, 0.2, 0.0;
  // Vertex 1: 0.4 toe + 0.4 shin + 0.1 root + 0.1 prop -> 0.8 left_knee, 0.2 pelvis.
  J.row(1) << 5, 4, 0, 6;
  W.row(1) << 0.4, 0.4, 0.1, 0.1;
  const std::vector<int> target = FoldTargets(kParents, kCanonical);
  const SkinWeights w = SparsifyWeights(FoldDenseWeights(J, W, target));
  EXPECT_EQ(ValidateSkinWeights(w), "");
  EXPECT_EQ(w.joints(0, 0), kLeftHip);
  EXPECT_NEAR(w.weights(0, 0), 0.8, 1e-12);
  EXPECT_EQ(w.joints(0, 1), kLeftKnee);
  EXPECT_NEAR(w.weights(0, 1), 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(w.weights(0, 2), 0.0);
  EXPECT_EQ(w.joints(1, 0), kLeftKnee);
  EXPECT_NEAR(w.weights(1, 0), 0.8, 1e-12);
  EXPECT_EQ(w.joints(1, 1), kPelvis);
  EXPECT_NEAR(w.weights(1, 1), 0.2, 1e-12);

  const std::vector<FoldedJoint> folded = FoldedJoints(J, W, kCanonical, target);
  ASSERT_EQ(folded.size(), 4u);  // root, twist, toe, prop carry weight
  EXPECT_EQ(folded[1].source_joint, 3);
  EXPECT_EQ(folded[1].canonical_joint, kLeftHip);
  EXPECT_NEAR(folded[1].total_weight, 0.3, 1e-12);
}

TEST(WeightFolding, RenormalisesAndSurvivesCyclicParents) {
  Eigen::MatrixXi J(1, 2);
  Eigen::MatrixXd W(1, 2);
  J << 0, 1;
  W << 0.2, 0.2;  // sums to 0.4 (a file with unnormalised weights)
  const std::vector<int> target = FoldTargets({1, 0}, {-1, -1});  // 0 <-> 1 cycle
  EXPECT_EQ(target, (std::vector<int>{kPelvis, kPelvis}));
  const Eigen::MatrixXd dense = FoldDenseWeights(J, W, target);
  EXPECT_NEAR(dense(0, kPelvis), 1.0, 1e-12);
}

}  // namespace
}  // namespace aura
