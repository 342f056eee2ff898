#include "core/motion/joint_position_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tests/motion/test_skeletons.h"

namespace aura {
namespace {

// The template with the actor's proportions: 8% larger, shorter upper arms, longer shins and
// thighs (each change on a whole observed segment, as EstimateSkeletonFromPositions models).
Skeleton Actor(const Skeleton& tmpl) {
  Skeleton s;
  s.rest_positions.row(0) = tmpl.rest_positions.row(0);
  for (int j = 1; j < kNumJoints; ++j) {
    double k = 1.08;
    if (j == kLeftElbow || j == kRightElbow) k *= 0.95;
    if (j == kLeftKnee || j == kRightKnee || j == kLeftAnkle || j == kRightAnkle) k *= 1.1;
    s.rest_positions.row(j) =
        s.rest_positions.row(kJointParents[j]) + k * tmpl.RestOffset(j).transpose();
  }
  s.rest_positions.col(1).array() -= s.rest_positions.col(1).minCoeff();
  return s;
}

// A smooth motion: slerp between random key poses, the body turned to face the camera (-Z).
std::vector<Pose> Motion(const Skeleton& s, int frames) {
  std::mt19937 rng(5);
  const Pose a = testing::RandomPose(s, rng, 0.6), b = testing::RandomPose(s, rng, 0.6);
  std::vector<Pose> poses(frames);
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(3.0, Eigen::Vector3d::UnitY()));
  for (int f = 0; f < frames; ++f) {
    const double t = static_cast<double>(f) / (frames - 1);
    for (int j = 0; j < kNumJoints; ++j) {
      poses[f].local_rotations[j] = a.local_rotations[j].slerp(t, b.local_rotations[j]);
    }
    poses[f].local_rotations[0] = turn * poses[f].local_rotations[0];
    poses[f].root_position = Eigen::Vector3d(0.3 * t, 0.95, 2.5 - 0.2 * t);
  }
  return poses;
}

JointPositionFrame Observe(const PositionLayout& layout, const Skeleton& s, const Pose& pose) {
  JointTransforms fk;
  ForwardKinematics(s, pose, &fk);
  JointPositionFrame x(layout.canonical.size(), 3);
  for (size_t i = 0; i < layout.canonical.size(); ++i) {
    const int c = layout.canonical[i];
    x.row(i) = c < 0 ? Eigen::RowVector3d(0.1, 1.7, 2.4) : fk.world_position[c].transpose();
  }
  return x;
}

struct FitRun {
  double max_error_m = 0, rms_error_m = 0;  // fitted mapped joints vs the noise-free truth
  int max_iterations = 0;
};

FitRun FitSequence(const PositionLayout& layout, double noise_m, bool drop_joints) {
  const Skeleton tmpl = testing::TestSkeleton(true);
  const Skeleton actor = Actor(tmpl);
  std::vector<Pose> poses = Motion(actor, 40);
  // Joints the rig does not see but which lie inside an observed segment (Kinect's spine1 and
  // collars, the middle finger's second joint, ...) stay straight: then the measured segment
  // lengths are constant and an exact fit exists. Real spines bend; see the noise test.
  std::array<bool, kNumJoints> seen{};
  for (int c : layout.canonical)
    if (c >= 0) seen[c] = true;
  for (Pose& p : poses) {
    for (int j = 1; j < kNumJoints; ++j) {
      if (!seen[j]) p.local_rotations[j] = Eigen::Quaterniond::Identity();
    }
  }
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, noise_m);
  std::vector<JointPositionFrame> clean, observed;
  for (const Pose& p : poses) {
    clean.push_back(Observe(layout, actor, p));
    JointPositionFrame x = clean.back();
    for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] += noise_m > 0 ? noise(rng) : 0.0;
    if (drop_joints && observed.size() % 3 == 1) x.row(7).setConstant(NAN);  // a hand point
    observed.push_back(x);
  }
  absl::StatusOr<Skeleton> estimated = EstimateSkeletonFromPositions(layout, tmpl, observed, 30);
  EXPECT_TRUE(estimated.ok()) << estimated.status();
  if (noise_m == 0) {
    for (int j = 1; j < kNumJoints; ++j) {
      EXPECT_NEAR(estimated->BoneLength(j), actor.BoneLength(j), 1e-9) << kJointNames[j];
    }
  }
  absl::StatusOr<JointPositionFitter> fitter =
      JointPositionFitter::Create(layout, *estimated, PositionFitOptions{});
  EXPECT_TRUE(fitter.ok());
  FitRun run;
  double sum = 0;
  int count = 0;
  JointTransforms fk;
  for (size_t f = 0; f < observed.size(); ++f) {
    Pose pose;
    const PositionFitReport report = fitter->Fit(observed[f], &pose);
    run.max_iterations = std::max(run.max_iterations, f == 0 ? 0 : report.iterations);
    ForwardKinematics(*estimated, pose, &fk);
    for (size_t i = 0; i < layout.canonical.size(); ++i) {
      if (layout.canonical[i] < 0 || !observed[f].row(i).allFinite()) continue;
      const double e =
          (fk.world_position[layout.canonical[i]] - clean[f].row(i).transpose()).norm();
      run.max_error_m = std::max(run.max_error_m, e);
      sum += e * e;
      ++count;
    }
  }
  run.rms_error_m = std::sqrt(sum / count);
  return run;
}

TEST(JointPositionFit, KinectV2PositionsFitBackWithinAMillimetre) {
  const FitRun run = FitSequence(KinectV2Layout(), 0.0, false);
  std::printf("[fit] kinect v2 exact: max %.2e m, rms %.2e m, <= %d iterations/frame\n",
              run.max_error_m, run.rms_error_m, run.max_iterations);
  EXPECT_LT(run.max_error_m, 1e-3);
}

TEST(JointPositionFit, AzureKinectPositionsFitBackWithinAMillimetre) {
  const FitRun run = FitSequence(AzureKinectLayout(), 0.0, false);
  std::printf("[fit] azure kinect exact: max %.2e m, rms %.2e m\n", run.max_error_m,
              run.rms_error_m);
  EXPECT_LT(run.max_error_m, 1e-3);
}

TEST(JointPositionFit, ToleratesNoise) {
  const FitRun run = FitSequence(KinectV2Layout(), 0.005, false);
  std::printf("[fit] kinect v2, 5 mm noise: max %.4f m, rms %.4f m\n", run.max_error_m,
              run.rms_error_m);
  EXPECT_LT(run.rms_error_m, 0.008);
  EXPECT_LT(run.max_error_m, 0.04);
}

TEST(JointPositionFit, SkipsMissingJoints) {
  const FitRun run = FitSequence(KinectV2Layout(), 0.0, true);
  std::printf("[fit] kinect v2, HandLeft missing every third frame: max %.2e m\n", run.max_error_m);
  EXPECT_LT(run.max_error_m, 1e-3);
}

TEST(JointPositionFit, RejectsBadInput) {
  PositionLayout empty{"none", {"a"}, {-1}};
  EXPECT_FALSE(JointPositionFitter::Create(empty, testing::TestSkeleton(true), {}).ok());
  std::vector<JointPositionFrame> wrong = {JointPositionFrame::Zero(3, 3)};
  EXPECT_FALSE(
      EstimateSkeletonFromPositions(KinectV2Layout(), testing::TestSkeleton(true), wrong, 1).ok());
}

}  // namespace
}  // namespace aura
