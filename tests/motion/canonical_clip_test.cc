#include "core/motion/canonical_clip.h"

#include <gtest/gtest.h>

#include <random>

#include "core/motion/bvh_joint_mapping.h"

namespace aura {
namespace {

Skeleton FanSkeleton() {
  Skeleton s;
  for (int j = 1; j < kNumJoints; ++j) {
    s.rest_positions.row(j) = s.rest_positions.row(kJointParents[j]) +
                              Eigen::RowVector3d(0.01 * (j % 5) - 0.02, 0.05 + 0.001 * j, 0.003 * j);
  }
  s.rest_positions.col(1).array() += 1.0;
  return s;
}

TEST(CanonicalClip, WriteReadRoundTripReproducesPosesAndOffsets) {
  const Skeleton skeleton = FanSkeleton();
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0, 1);
  std::vector<Pose> poses(5);
  for (Pose& p : poses) {
    p.root_position = Eigen::Vector3d(n(rng), 1 + 0.1 * n(rng), n(rng));
    for (auto& q : p.local_rotations) {
      q = Eigen::Quaterniond(Eigen::AngleAxisd(2.5 * std::abs(n(rng)),
                                               Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized()));
    }
  }
  const BvhClip clip = MakeCanonicalClip(skeleton, poses, 1.0 / 60);
  auto text = WriteBvh(clip);
  ASSERT_TRUE(text.ok()) << text.status();
  auto parsed = ParseBvh(*text, "canonical.bvh");
  ASSERT_TRUE(parsed.ok()) << parsed.status();
  EXPECT_NEAR(parsed->frame_time_s, 1.0 / 60, 1e-6);

  auto source = AutoMapBvhJoints(*parsed);
  ASSERT_TRUE(source.ok()) << source.status();
  EXPECT_EQ(source->map_name, "canonical");
  EXPECT_EQ(source->num_mapped, kNumJoints);

  auto motion = ReadCanonicalClip(*parsed);
  ASSERT_TRUE(motion.ok()) << motion.status();
  ASSERT_EQ(motion->poses.size(), poses.size());
  for (int j = 1; j < kNumJoints; ++j) {
    EXPECT_LT((motion->skeleton.RestOffset(j) - skeleton.RestOffset(j)).norm(), 1e-5) << j;
  }
  for (size_t f = 0; f < poses.size(); ++f) {
    EXPECT_LT((motion->poses[f].root_position - poses[f].root_position).norm(), 1e-5);
    for (int j = 0; j < kNumJoints; ++j) {
      EXPECT_LT(motion->poses[f].local_rotations[j].angularDistance(poses[f].local_rotations[j]),
                1e-5)
          << "frame " << f << " joint " << kJointNames[j];
    }
  }
}

TEST(CanonicalClip, EulerCurvesAreUnwrapped) {
  const Skeleton skeleton = FanSkeleton();
  std::vector<Pose> poses(40);
  for (size_t f = 0; f < poses.size(); ++f) {
    poses[f].local_rotations[kLeftElbow] =
        Eigen::AngleAxisd(0.25 * static_cast<double>(f), Eigen::Vector3d::UnitZ());
  }
  const BvhClip clip = MakeCanonicalClip(skeleton, poses, 1.0 / 30);
  const int elbow = clip.JointIndex("left_elbow");
  const int column = clip.joints[elbow].first_channel;  // Zrotation
  for (int f = 1; f < clip.NumFrames(); ++f) {
    EXPECT_NEAR(clip.frames(f, column) - clip.frames(f - 1, column), 0.25 * 180 / M_PI, 1e-6);
  }
}

TEST(CanonicalClip, RefusesAClipWithoutTheCanonicalJoints) {
  BvhClip clip;
  clip.joints.push_back(BvhJoint{"hip", -1, Eigen::Vector3d::Zero(), {}, 0, false, {}});
  EXPECT_FALSE(ReadCanonicalClip(clip).ok());
}

}  // namespace
}  // namespace aura
