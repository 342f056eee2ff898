// Broad phase: segment distance known answers, capsule placement, conservativeness of the
// cylinder-in-capsule test, and the part pairs of two box characters.
#include "core/collision/broad_phase.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "core/collision/posed_character.h"
#include "tests/collision/test_characters.h"

namespace aura {
namespace {

using V3 = Eigen::Vector3d;

// Dense sampling of both segments: the reference for SegmentSegmentDistance (to ~1e-3 of
// the segment lengths).
double SampledDistance(const V3& p0, const V3& p1, const V3& q0, const V3& q1) {
  double best = INFINITY;
  constexpr int kSteps = 400;
  for (int i = 0; i <= kSteps; ++i) {
    const V3 p = p0 + (p1 - p0) * (double(i) / kSteps);
    for (int j = 0; j <= kSteps; ++j) {
      best = std::min(best, (p - (q0 + (q1 - q0) * (double(j) / kSteps))).norm());
    }
  }
  return best;
}

TEST(BroadPhaseTest, SegmentDistanceKnownAnswers) {
  // Perpendicular, crossing in projection, 1 apart.
  EXPECT_NEAR(SegmentSegmentDistance(V3(-1, 0, 0), V3(1, 0, 0), V3(0, -1, 1), V3(0, 1, 1)), 1,
              1e-15);
  // Parallel with overlapping extent, and parallel end to end.
  EXPECT_NEAR(SegmentSegmentDistance(V3(0, 0, 0), V3(1, 0, 0), V3(0.5, 2, 0), V3(3, 2, 0)), 2,
              1e-15);
  EXPECT_NEAR(SegmentSegmentDistance(V3(0, 0, 0), V3(1, 0, 0), V3(2, 1, 0), V3(3, 1, 0)),
              std::sqrt(2.0), 1e-15);
  // Collinear and disjoint; intersecting.
  EXPECT_NEAR(SegmentSegmentDistance(V3(0, 0, 0), V3(1, 0, 0), V3(3, 0, 0), V3(2, 0, 0)), 1, 1e-15);
  EXPECT_NEAR(SegmentSegmentDistance(V3(-1, 0, 0), V3(1, 0, 0), V3(0, -1, 0), V3(0, 1, 0)), 0,
              1e-15);
  // Degenerate segments: point-point, point-segment (both orders).
  EXPECT_NEAR(SegmentSegmentDistance(V3(0, 0, 0), V3(0, 0, 0), V3(3, 4, 0), V3(3, 4, 0)), 5, 1e-15);
  EXPECT_NEAR(SegmentSegmentDistance(V3(0, 2, 0), V3(0, 2, 0), V3(-1, 0, 0), V3(1, 0, 0)), 2,
              1e-15);
  EXPECT_NEAR(SegmentSegmentDistance(V3(-1, 0, 0), V3(1, 0, 0), V3(5, 0, 0), V3(5, 0, 0)), 4,
              1e-15);
}

TEST(BroadPhaseTest, SegmentDistanceMatchesDenseSampling) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const auto r = [&] { return V3(u(rng), u(rng), u(rng)); };
  for (int trial = 0; trial < 30; ++trial) {
    const V3 p0 = r(), p1 = r(), q0 = r(), q1 = r();
    const double exact = SegmentSegmentDistance(p0, p1, q0, q1);
    const double sampled = SampledDistance(p0, p1, q0, q1);
    EXPECT_LE(exact, sampled + 1e-12) << trial;  // never above a true distance
    EXPECT_NEAR(exact, sampled, 1e-2) << trial;
  }
}

TEST(BroadPhaseTest, CapsuleFollowsTheJointAndHoldsTheCylinder) {
  BoneCylinder c;
  c.joint = kLeftElbow;
  c.axis_origin_bone = V3(0, 0.01, 0);
  c.axis_dir_bone = V3(1, 0, 0);
  c.radius_m = 0.05;
  c.min_t_m = -0.02;
  c.max_t_m = 0.25;
  JointTransforms joints;
  for (int j = 0; j < kNumJoints; ++j) {
    joints.world_rotation[j].setIdentity();
    joints.world_position[j].setZero();
  }
  const Eigen::Matrix3d rot =
      Eigen::AngleAxisd(std::numbers::pi / 2, V3::UnitZ()).toRotationMatrix();
  joints.world_rotation[kLeftElbow] = rot;
  joints.world_position[kLeftElbow] = V3(1, 2, 3);
  const Capsule cap = CapsuleAroundCylinder(c, joints);
  // Rotating +X by 90 degrees about Z gives +Y; the origin offset (0, 0.01, 0) becomes -X.
  EXPECT_TRUE(cap.p0.isApprox(V3(1 - 0.01, 2 - 0.02, 3), 1e-14));
  EXPECT_TRUE(cap.p1.isApprox(V3(1 - 0.01, 2 + 0.25, 3), 1e-14));
  EXPECT_EQ(cap.radius_m, 0.05);

  // Conservative: every point the cylinder contains is within the capsule.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  int contained = 0;
  for (int i = 0; i < 20000; ++i) {
    const V3 p = V3(1, 2, 3) + V3(u(rng), u(rng), u(rng));
    if (!c.Contains(p, joints)) continue;
    ++contained;
    EXPECT_LE(SegmentSegmentDistance(p, p, cap.p0, cap.p1), cap.radius_m + 1e-12);
  }
  EXPECT_GT(contained, 50);
}

TEST(BroadPhaseTest, CapsuleOverlapIsClosed) {
  const Capsule a{V3(0, 0, 0), V3(1, 0, 0), 0.5};
  Capsule b{V3(0, 1, 0), V3(1, 1, 0), 0.5};
  EXPECT_TRUE(CapsulesOverlap(a, b));  // touching
  b.radius_m = 0.49;
  EXPECT_FALSE(CapsulesOverlap(a, b));
}

// A: torso box at the origin (pelvis part) and a hand box at x = 1 (left-hand part). B: the
// same character moved by (-0.15, -0.25, -0.15), so A's torso skin dips into B's torso aura.
TEST(BroadPhaseTest, PairsTheTorsosAndExcludesTheFarHands) {
  using testing_collision::TestBox;
  const CharacterModel m = testing_collision::MakeBoxCharacter(
      {TestBox{}, TestBox{V3(1, 0, 0), 0.05, 0.05, kLeftWrist}});
  PosedCharacter pa(BuildCollisionModel(m)), pb(BuildCollisionModel(m));
  Pose pose = Pose::Rest(m.body.skeleton);
  PoseCharacter(m, pose, &pa);
  pose.root_position = V3(-0.15, -0.25, -0.15);
  PoseCharacter(m, pose, &pb);

  PartPairs pairs;
  BroadPhase(m.cylinders, pa.joints, m.cylinders, pb.joints, &pairs);
  const auto has = [&](int i, int j) { return (pairs.aura_parts_of[i] >> j) & 1; };
  EXPECT_TRUE(has(kPartPelvis, kPartPelvis));
  EXPECT_FALSE(has(kPartPelvis, kPartLeftHand));
  EXPECT_FALSE(has(kPartLeftHand, kPartPelvis));
  // Only the two non-empty parts take part: every other cylinder is empty.
  for (int k = 0; k < pairs.count; ++k) {
    EXPECT_TRUE(pairs.pairs[k].skin_part == kPartPelvis ||
                pairs.pairs[k].skin_part == kPartLeftHand);
    EXPECT_TRUE(pairs.pairs[k].aura_part == kPartPelvis ||
                pairs.pairs[k].aura_part == kPartLeftHand);
  }

  // 3 m apart along X nothing pairs.
  pose.root_position = V3(3, 0, 0);
  PoseCharacter(m, pose, &pb);
  BroadPhase(m.cylinders, pa.joints, m.cylinders, pb.joints, &pairs);
  EXPECT_EQ(pairs.count, 0);
}

}  // namespace
}  // namespace aura
