#include "core/motion/bone_direction_retarget.h"

#include <gtest/gtest.h>

#include <random>

#include "core/motion/skeleton_from_bvh.h"
#include "tests/motion/test_skeletons.h"

namespace aura {
namespace {

struct Fixture {
  Skeleton source_rest = testing::TestSkeleton(/*a_pose=*/false);  // the capture's T-pose
  std::vector<Pose> truth;
  BvhClip clip;
  BvhJointMapping source;

  explicit Fixture(int frames) {
    std::mt19937 rng(11);
    for (int f = 0; f < frames; ++f) truth.push_back(testing::RandomPose(source_rest, rng, 1.2));
    clip = testing::CanonicalBvh(source_rest, truth, 100.0);  // centimetres
    source = *MapBvhJoints(clip, *ParseJointMap(testing::IdentityMapText(), "id"));
  }
};

Eigen::Vector3d Unit(const JointTransforms& fk, int from, int to) {
  return (fk.world_position[to] - fk.world_position[from]).normalized();
}

TEST(BoneDirectionRetarget, TPoseMotionOnAPoseTargetKeepsBoneDirections) {
  Fixture fx(20);
  const Skeleton target = testing::TestSkeleton(/*a_pose=*/true, 1.60, 0.9);
  RetargetOptions options;
  options.source_scale = 0.01;
  absl::StatusOr<BoneDirectionRetargeter> r =
      BoneDirectionRetargeter::Create(fx.clip, fx.source, target, options);
  ASSERT_TRUE(r.ok()) << r.status();
  BvhLocalPose local;
  BvhWorldPose world;
  JointTransforms truth_fk, out_fk;
  int checked = 0;
  for (int f = 0; f < fx.clip.NumFrames(); ++f) {
    EvaluateBvhFrame(fx.clip, f, &local);
    Pose out;
    r->Retarget(local, &world, &out);
    ForwardKinematics(fx.source_rest, fx.truth[f], &truth_fk);
    ForwardKinematics(target, out, &out_fk);
    EXPECT_LT((out.root_position - fx.truth[f].root_position).norm(), 1e-9);
    for (int j = 0; j < kNumJoints; ++j) {
      const int k = r->aim(j);
      if (k < 0) continue;
      EXPECT_LT((Unit(out_fk, j, k) - Unit(truth_fk, j, k)).norm(), 1e-6)
          << kJointNames[j] << " frame " << f;
      ++checked;
    }
    // Where the rest directions agree (uniformly scaled spine), rotations carry over as such.
    for (int j : {kPelvis, kSpine1, kSpine2}) {
      EXPECT_LT(out.local_rotations[j].angularDistance(fx.truth[f].local_rotations[j]), 1e-6);
    }
  }
  EXPECT_EQ(checked, 20 * 39);  // every joint with a child, End Sites included
}

TEST(BoneDirectionRetarget, RestToRestIsIdentity) {
  const Skeleton rest = testing::TestSkeleton(true);
  const BvhClip clip = testing::CanonicalBvh(rest, {Pose::Rest(rest)}, 1.0);
  const BvhJointMapping source =
      *MapBvhJoints(clip, *ParseJointMap(testing::IdentityMapText(), "id"));
  RetargetOptions options;
  options.source_height_m = 1.67;  // = stature in file units (metres here): scale 1
  absl::StatusOr<RetargetedMotion> motion = RetargetClip(clip, source, rest, options);
  ASSERT_TRUE(motion.ok()) << motion.status();
  EXPECT_NEAR(motion->scale, 1.0, 1e-12);
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_LT(motion->poses[0].local_rotations[j].angularDistance(Eigen::Quaterniond::Identity()),
              1e-9)
        << kJointNames[j];
  }
  EXPECT_LT((motion->poses[0].root_position - rest.rest_positions.row(0).transpose()).norm(),
            1e-12);
}

TEST(BoneDirectionRetarget, EstimatedActorSkeletonReplaysTheCapture) {
  Fixture fx(5);
  absl::StatusOr<Skeleton> actor =
      EstimateSkeletonFromBvh(fx.clip, fx.source, 0.01, testing::TestSkeleton(true, 1.9));
  ASSERT_TRUE(actor.ok()) << actor.status();
  EXPECT_LT((actor->rest_positions - fx.source_rest.rest_positions).cwiseAbs().maxCoeff(), 1e-12);
  RetargetOptions options;
  options.source_scale = 0.01;
  absl::StatusOr<RetargetedMotion> motion = RetargetClip(fx.clip, fx.source, *actor, options);
  ASSERT_TRUE(motion.ok());
  JointTransforms a, b;
  for (int f = 0; f < 5; ++f) {
    ForwardKinematics(fx.source_rest, fx.truth[f], &a);
    ForwardKinematics(*actor, motion->poses[f], &b);
    for (int j = 0; j < kNumJoints; ++j) {
      EXPECT_LT((a.world_position[j] - b.world_position[j]).norm(), 1e-9) << kJointNames[j];
    }
  }
}

TEST(BoneDirectionRetarget, MissingJointsAreInterpolatedAndScaleIsRequired) {
  Fixture fx(1);
  // Drop spine2 and the third finger segments from the map.
  JointMap map = *ParseJointMap(testing::IdentityMapText(), "id");
  std::erase_if(map.entries, [](const auto& e) {
    return e.second == kSpine2 || (e.second >= kLeftIndex1 && (e.second - kLeftIndex1) % 3 == 2);
  });
  const BvhJointMapping source = *MapBvhJoints(fx.clip, map);
  EXPECT_EQ(source.num_mapped, kNumJoints - 11);
  EXPECT_FALSE(SourceScale(fx.clip, source, RetargetOptions{}).ok());
  const Skeleton tmpl = testing::TestSkeleton(false, 1.75);
  absl::StatusOr<Skeleton> actor = EstimateSkeletonFromBvh(fx.clip, source, 0.01, tmpl);
  ASSERT_TRUE(actor.ok());
  // spine2 on the spine1 -> spine3 line at the template's length fraction.
  const Eigen::RowVector3d s1 = actor->rest_positions.row(kSpine1),
                           s3 = actor->rest_positions.row(kSpine3);
  const double t = tmpl.BoneLength(kSpine2) / (tmpl.BoneLength(kSpine2) + tmpl.BoneLength(kSpine3));
  EXPECT_LT((actor->rest_positions.row(kSpine2) - ((1 - t) * s1 + t * s3)).norm(), 1e-12);
  // Same-proportion template: the extrapolated finger tips land where the source's are.
  EXPECT_LT(
      (actor->rest_positions.row(kLeftIndex3) - fx.source_rest.rest_positions.row(kLeftIndex3))
          .norm(),
      1e-3);
  RetargetOptions options;
  options.source_scale = 0.01;
  absl::StatusOr<RetargetedMotion> motion = RetargetClip(fx.clip, source, *actor, options);
  ASSERT_TRUE(motion.ok());
  EXPECT_LT(
      motion->poses[0].local_rotations[kSpine2].angularDistance(Eigen::Quaterniond::Identity()),
      1e-12);
  // spine1 -> spine3 still points where the capture's does, through the filled joint; only
  // the capture's bend at spine2 is lost (the straight pair cannot shorten), a few mm here.
  JointTransforms a, b;
  ForwardKinematics(fx.source_rest, fx.truth[0], &a);
  ForwardKinematics(*actor, motion->poses[0], &b);
  EXPECT_LT((Unit(a, kSpine1, kSpine3) - Unit(b, kSpine1, kSpine3)).norm(), 1e-9);
  EXPECT_LT((Unit(a, kSpine3, kNeck) - Unit(b, kSpine3, kNeck)).norm(), 1e-9);
  EXPECT_LT((a.world_position[kNeck] - b.world_position[kNeck]).norm(), 0.01);
}

}  // namespace
}  // namespace aura
