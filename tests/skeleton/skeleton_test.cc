#include "core/skeleton/skeleton.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace aura {
namespace {

Skeleton TwoMetreStick() {
  Skeleton s;
  // Every joint 0.1 m above its parent: FK results are easy to predict.
  for (int j = 1; j < kNumJoints; ++j) {
    s.rest_positions.row(j) = s.rest_positions.row(kJointParents[j]) + Eigen::RowVector3d(0, 0.1, 0);
  }
  return s;
}

TEST(Joints, OrderNamesAndParentsAreSmplH) {
  EXPECT_EQ(kJointNames[0], "pelvis");
  EXPECT_EQ(kJointNames[kLeftWrist], "left_wrist");
  EXPECT_EQ(kJointNames[kLeftIndex1], "left_index1");
  EXPECT_EQ(kJointNames[kRightThumb3], "right_thumb3");
  EXPECT_EQ(kJointParents[kLeftIndex1], kLeftWrist);
  EXPECT_EQ(kJointParents[kRightThumb1], kRightWrist);
  EXPECT_EQ(kJointParents[kHead], kNeck);
  std::set<std::string_view> names(kJointNames.begin(), kJointNames.end());
  EXPECT_EQ(names.size(), static_cast<size_t>(kNumJoints));
  for (int j = 1; j < kNumJoints; ++j) EXPECT_LT(kJointParents[j], j) << kJointNames[j];
}

TEST(Joints, MirrorSwapsSidesAndKeepsMidline) {
  EXPECT_EQ(MirrorJoint(kLeftElbow), kRightElbow);
  EXPECT_EQ(MirrorJoint(kRightRing2), kLeftRing2);
  EXPECT_EQ(MirrorJoint(kSpine2), kSpine2);
  for (int j = 0; j < kNumJoints; ++j) EXPECT_EQ(MirrorJoint(MirrorJoint(j)), j);
}

TEST(ForwardKinematics, RestPoseReproducesRestPositions) {
  Skeleton s = TwoMetreStick();
  s.rest_positions.rowwise() += Eigen::RowVector3d(0.3, 1.0, -0.2);
  JointTransforms t;
  ForwardKinematics(s, Pose::Rest(s), &t);
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_LT((t.world_position[j] - s.rest_positions.row(j).transpose()).norm(), 1e-12);
    EXPECT_TRUE(t.world_rotation[j].isIdentity(1e-12));
  }
}

TEST(ForwardKinematics, RotatingAJointMovesItsDescendantsOnly) {
  const Skeleton s = TwoMetreStick();
  Pose pose = Pose::Rest(s);
  // Quarter turn about +Z at the left hip: the knee, 0.1 m above the hip, swings to -X.
  pose.local_rotations[kLeftHip] = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ());
  JointTransforms t;
  ForwardKinematics(s, pose, &t);
  const Eigen::Vector3d hip = t.world_position[kLeftHip];
  EXPECT_LT((t.world_position[kLeftKnee] - (hip + Eigen::Vector3d(-0.1, 0, 0))).norm(), 1e-12);
  EXPECT_LT((t.world_position[kRightKnee] - s.rest_positions.row(kRightKnee).transpose()).norm(),
            1e-12);
}

TEST(SkinningTransforms, MapRestPointsRigidlyWithTheirJoint) {
  const Skeleton s = TwoMetreStick();
  Pose pose = Pose::Rest(s);
  pose.root_position += Eigen::Vector3d(1, 2, 3);
  pose.local_rotations[kSpine1] = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized());
  JointTransforms t;
  ForwardKinematics(s, pose, &t);
  SkinningTransforms m;
  ComputeSkinningTransforms(s, t, &m);
  // A joint's own rest position maps to its posed position.
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_LT((m[j] * Eigen::Vector3d(s.rest_positions.row(j)) - t.world_position[j]).norm(),
              1e-12);
  }
  // Bone lengths are preserved by any pose.
  for (int j = 1; j < kNumJoints; ++j) {
    EXPECT_NEAR((t.world_position[j] - t.world_position[kJointParents[j]]).norm(),
                s.BoneLength(j), 1e-12);
  }
}

}  // namespace
}  // namespace aura

namespace aura {
namespace {

TEST(WithBoneLengths, KeepsDirectionsAndTakesLengths) {
  Skeleton shape;
  for (int j = 1; j < kNumJoints; ++j) {
    shape.rest_positions.row(j) =
        shape.rest_positions.row(kJointParents[j]) + Eigen::RowVector3d(0.01 * (j % 3), 0.1, 0.02);
  }
  std::array<double, kNumJoints> lengths{};
  for (int j = 1; j < kNumJoints; ++j) lengths[j] = 0.05 + 0.001 * j;
  const Skeleton s = WithBoneLengths(shape, lengths);
  for (int j = 1; j < kNumJoints; ++j) {
    EXPECT_NEAR(s.BoneLength(j), lengths[j], 1e-12);
    EXPECT_LT((s.RestOffset(j).normalized() - shape.RestOffset(j).normalized()).norm(), 1e-12);
  }
  EXPECT_NEAR(s.rest_positions.col(1).minCoeff(), shape.rest_positions.col(1).minCoeff(), 1e-12);
}

}  // namespace
}  // namespace aura
