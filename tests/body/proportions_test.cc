#include "core/body/proportions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace aura {
namespace {

Eigen::Vector3d P(const Skeleton& s, int j) { return s.rest_positions.row(j).transpose(); }

TEST(Proportions, AverageManIsSymmetricAPoseFacingPlusZ) {
  const BodyShape man{.name = "m", .height_m = 1.78, .mass_kg = 75};
  const Skeleton s = SkeletonForShape(man);
  for (int j = 0; j < kNumJoints; ++j) {
    const int m = MirrorJoint(j);
    EXPECT_NEAR(s.rest_positions(j, 0), -s.rest_positions(m, 0), 1e-12) << kJointNames[j];
    EXPECT_NEAR(s.rest_positions(j, 1), s.rest_positions(m, 1), 1e-12) << kJointNames[j];
    if (kJointNames[j].starts_with("left_")) {
      EXPECT_GT(s.rest_positions(j, 0), 0) << kJointNames[j];
    }
    if (j != kPelvis) {
      EXPECT_GT(s.BoneLength(j), 0.01) << kJointNames[j];
    }
  }
  // Arms 40 degrees below horizontal.
  const Eigen::Vector3d arm = P(s, kLeftWrist) - P(s, kLeftShoulder);
  EXPECT_NEAR(std::atan2(-arm.y(), arm.x()) * 180 / std::numbers::pi, 40, 1e-9);
  // Toes forward, head above the pelvis, ankles above the floor.
  EXPECT_GT(P(s, kLeftFoot).z(), P(s, kLeftAnkle).z() + 0.1);
  EXPECT_NEAR(P(s, kHead).y(), 0.895 * 1.78, 1e-12);
  EXPECT_GT(P(s, kLeftAnkle).y(), 0.05);
  EXPECT_LT(P(s, kLeftAnkle).y(), 0.1);
  // Anthropometric lengths (Drillis & Contini): thigh ~0.245 H, upper arm 0.186 H.
  EXPECT_NEAR(s.BoneLength(kLeftKnee), 0.23 * 1.78, 0.02);
  EXPECT_NEAR(s.BoneLength(kLeftElbow), 0.186 * 1.78, 1e-9);
  // Legs slightly apart: ankles wider than hips.
  EXPECT_GT(P(s, kLeftAnkle).x(), P(s, kLeftHip).x() + 0.02);
}

TEST(Proportions, ThumbPointsForwardAndAwayFromTheFingers) {
  const Skeleton s = SkeletonForShape({.name = "m", .height_m = 1.78, .mass_kg = 75});
  const HandFrame hf = HandFrameOf(s, /*left=*/true);
  EXPECT_NEAR(hf.length, 0.108 * 1.78, 1e-3);
  EXPECT_GT(hf.s.z(), 0.5);  // thumb side is the front
  EXPECT_LT(hf.n.y(), -0.5);  // palm faces down
  const Eigen::Vector3d thumb = FingertipCentre(s, kLeftThumb3) - P(s, kLeftThumb1);
  const Eigen::Vector3d index = FingertipCentre(s, kLeftIndex3) - P(s, kLeftIndex1);
  const double angle = std::acos(thumb.normalized().dot(index.normalized())) * 180 / std::numbers::pi;
  EXPECT_GT(angle, 30);
  // Fingertips spread: neighbouring tips further apart than knuckles.
  const double knuckles = (P(s, kLeftIndex1) - P(s, kLeftMiddle1)).norm();
  const double tips = (FingertipCentre(s, kLeftIndex3) - FingertipCentre(s, kLeftMiddle3)).norm();
  EXPECT_GT(tips, knuckles + 0.005);
}

TEST(Proportions, ScalesWithHeightAndLimbRatios) {
  const BodyShape base{.name = "m", .height_m = 1.60, .mass_kg = 60};
  BodyShape longer = base;
  longer.leg_length = 1.1;
  longer.arm_length = 1.1;
  const Skeleton a = SkeletonForShape(base), b = SkeletonForShape(longer);
  EXPECT_NEAR(b.BoneLength(kLeftKnee) / a.BoneLength(kLeftKnee), 1.1, 1e-3);  // abduction
  EXPECT_NEAR(b.BoneLength(kLeftElbow) / a.BoneLength(kLeftElbow), 1.1, 1e-9);
  EXPECT_NEAR(b.rest_positions(kHead, 1), a.rest_positions(kHead, 1), 1e-12);  // stature kept
  const Skeleton tall = SkeletonForShape({.name = "t", .height_m = 2.0, .mass_kg = 90});
  EXPECT_NEAR(tall.BoneLength(kLeftElbow) / a.BoneLength(kLeftElbow), 2.0 / 1.6, 1e-9);
  BodyShape woman = base;
  woman.female = 1;
  const Skeleton w = SkeletonForShape(woman);
  EXPECT_LT(w.rest_positions(kLeftShoulder, 0), a.rest_positions(kLeftShoulder, 0));
  EXPECT_GT(w.rest_positions(kLeftHip, 0), a.rest_positions(kLeftHip, 0));
}

}  // namespace
}  // namespace aura
