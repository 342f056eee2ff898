#include "core/metrics/motion_quality.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace aura::metrics {
namespace {

// Joint frames with every bone of the canonical tree pointing along `direction` (unit), each
// 10 cm long, the root at `root`. Only positions matter to these metrics.
JointTransforms StraightChain(const Eigen::Vector3d& root, const Eigen::Vector3d& direction) {
  JointTransforms t;
  t.world_rotation.fill(Eigen::Matrix3d::Identity());
  t.world_position[0] = root;
  for (int j = 1; j < kNumJoints; ++j)
    t.world_position[j] = t.world_position[kJointParents[j]] + 0.1 * direction;
  return t;
}

// A skeleton whose rest foot joints (ankles and toe bases) all sit at `rest_height`.
Skeleton FeetAtHeight(double rest_height) {
  Skeleton s;
  for (int j : kFootJoints) s.rest_positions(j, 1) = rest_height;
  return s;
}

// Joint frames with every foot joint at (x, y, 0).
JointTransforms FeetAt(double x, double y) {
  JointTransforms t = StraightChain(Eigen::Vector3d(0, 1, 0), Eigen::Vector3d::UnitY());
  for (int j : kFootJoints) t.world_position[j] = Eigen::Vector3d(x, y, 0);
  return t;
}

TEST(BoneDirectionError, IdenticalMotionsGiveZero) {
  const JointTransforms t = StraightChain(Eigen::Vector3d(0.3, 1, 0), Eigen::Vector3d(0, 0.6, 0.8));
  EXPECT_NEAR(BoneDirectionErrorDeg(t, t), 0.0, 1e-12);
}

TEST(BoneDirectionError, EveryBoneTiltedThirtyDegreesGivesThirty) {
  const double a = 30.0 * std::numbers::pi / 180.0;
  const JointTransforms source = StraightChain(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitY());
  // Translation and bone length do not matter, only directions.
  JointTransforms target =
      StraightChain(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(std::sin(a), std::cos(a), 0));
  EXPECT_NEAR(BoneDirectionErrorDeg(target, source), 30.0, 1e-9);
}

TEST(FootContact, DetectorUsesHeightAndSpeedThresholds) {
  const double fps = 30.0, rest = 0.08;
  const Eigen::Vector3d p(0, rest + 0.03, 0);
  EXPECT_TRUE(IsFootInContact(p, p, rest, fps));  // still, 3 cm up
  EXPECT_FALSE(IsFootInContact(p + Eigen::Vector3d(0, 0.03, 0), p + Eigen::Vector3d(0, 0.03, 0),
                               rest, fps));                                           // 6 cm up
  EXPECT_TRUE(IsFootInContact(p, p + Eigen::Vector3d(0.1 / fps, 0, 0), rest, fps));   // 0.1 m/s
  EXPECT_FALSE(IsFootInContact(p, p + Eigen::Vector3d(0.3 / fps, 0, 0), rest, fps));  // 0.3 m/s
  const FootContactThresholds loose{.max_height_above_rest_m = 0.05, .max_speed_m_per_s = 0.5};
  EXPECT_TRUE(IsFootInContact(p, p + Eigen::Vector3d(0.3 / fps, 0, 0), rest, fps, loose));
}

TEST(FootContact, WholeClipDetection) {
  const double fps = 30.0;
  std::vector<JointTransforms> clip = {FeetAt(0, 0.05), FeetAt(0, 0.05), FeetAt(0, 0.30),
                                       FeetAt(0, 0.30)};
  const std::vector<FootContacts> c = DetectFootContacts(clip, FeetAtHeight(0.05), fps);
  ASSERT_EQ(c.size(), 4u);
  for (std::size_t k = 0; k < kFootJoints.size(); ++k) {
    EXPECT_TRUE(c[0][k]);
    EXPECT_TRUE(c[1][k]);
    EXPECT_FALSE(c[2][k]);  // lifted 25 cm in one frame: high and fast
    EXPECT_FALSE(c[3][k]);  // still but 25 cm up
  }
}

// The source stands still with its feet on the ground; the target's feet slide along x at
// 0.3 m/s, i.e. 1 cm per frame at 30 fps: skate is 1 cm per contact frame.
TEST(FootSkate, SlidingFootDuringContactGivesItsDisplacementPerFrame) {
  const double fps = 30.0, speed = 0.3;
  std::vector<JointTransforms> source, target;
  for (int t = 0; t < 20; ++t) {
    source.push_back(FeetAt(0.0, 0.05));
    target.push_back(FeetAt(speed * t / fps, 0.05));
  }
  EXPECT_NEAR(FootSkateCm(target, source, FeetAtHeight(0.05), fps), 1.0, 1e-9);
  // Vertical motion is not skate.
  for (int t = 0; t < 20; ++t) target[t] = FeetAt(0.0, 0.05 + 0.001 * t);
  EXPECT_NEAR(FootSkateCm(target, source, FeetAtHeight(0.05), fps), 0.0, 1e-12);
}

TEST(FootSkate, NoSourceContactMeansNothingCounts) {
  const double fps = 30.0;
  std::vector<JointTransforms> source, target;
  for (int t = 0; t < 10; ++t) {
    source.push_back(FeetAt(0.0, 0.5));  // the source hangs 45 cm above its rest foot height
    target.push_back(FeetAt(0.1 * t, 0.05));
  }
  EXPECT_EQ(FootSkateCm(target, source, FeetAtHeight(0.05), fps), 0.0);
  SkateSum sum;
  AddFootSkate(target[0], target[1], FootContacts{}, &sum);
  EXPECT_EQ(sum.count, 0);
}

TEST(Jitter, ConstantVelocityHasZeroAcceleration) {
  const double fps = 60.0;
  std::vector<JointTransforms> clip;
  for (int t = 0; t < 30; ++t) {
    clip.push_back(StraightChain(Eigen::Vector3d(0.7 * t / fps, 1.0, -0.2 * t / fps),
                                 Eigen::Vector3d::UnitY()));
  }
  EXPECT_NEAR(MeanJointAcceleration(clip, fps), 0.0, 1e-8);
}

// Every joint moves as y = A sin(w t): |a| = A w^2 |sin(w t)|, whose mean over whole periods is
// 2 A w^2 / pi. The second difference underestimates w^2 by a factor 1 - (w h)^2 / 12.
TEST(Jitter, SinusoidHasAnalyticMeanAcceleration) {
  const double fps = 120.0, amplitude = 0.1, w = 2.0 * std::numbers::pi * 1.5;  // 1.5 Hz
  std::vector<JointTransforms> clip;
  const int frames = static_cast<int>(fps / 1.5) * 10 + 2;  // 10 periods plus the 2 lead-in frames
  for (int t = 0; t < frames; ++t) {
    clip.push_back(StraightChain(Eigen::Vector3d(0, 1.0 + amplitude * std::sin(w * t / fps), 0),
                                 Eigen::Vector3d::UnitY()));
  }
  const double expected = 2.0 * amplitude * w * w / std::numbers::pi;
  EXPECT_NEAR(MeanJointAcceleration(clip, fps), expected, 0.005 * expected);
  EXPECT_EQ(MeanJointAcceleration(std::span(clip).first(2), fps), 0.0);
}

}  // namespace
}  // namespace aura::metrics
