// Per-frame solve time with ~500 interaction constraints over a short warm-started sequence.
// Prints the figures; asserts nothing about time (machines and loads differ).
#include <gtest/gtest.h>

#include <chrono>
#include <ctime>
#include <cstdio>
#include <random>

#include "core/ik/pose_blend.h"
#include "core/ik/two_character_ik.h"
#include "tests/ik/test_character.h"

namespace aura::ik {
namespace {

// This thread's CPU time in ms: less sensitive than wall time to the shared machine's load.
double CpuMs() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

void RunSequence(bool freeze_fingers, int num_constraints) {
  const testing::TestCharacter a = testing::MakeTestCharacter(1.0);
  const testing::TestCharacter b = testing::MakeTestCharacter(0.85);
  std::mt19937 rng(9);
  const auto constraints = testing::RandomConstraints(a, b, num_constraints, &rng);
  IkOptions options;
  if (freeze_fingers) {
    for (auto& joints : options.optimize_joint) {
      for (int j = kLeftIndex1; j < kNumJoints; ++j) joints[j] = false;
    }
  }
  TwoCharacterIk ik(a.View(), b.View(), options);
  // A source motion: interpolate between two random poses per character over the frames.
  const Pose a0 = testing::RandomPose(&rng, {0, 0.95, 0}, 0.4);
  const Pose a1 = testing::RandomPose(&rng, {0, 0.95, 0}, 0.4);
  const Pose b0 = testing::RandomPose(&rng, {0.4, 0.8, 0.2}, 0.4);
  const Pose b1 = testing::RandomPose(&rng, {0.4, 0.8, 0.2}, 0.4);
  const int kFrames = 30;
  std::array<Pose, 2> poses = {a0, b0};
  double total_ms = 0, max_ms = 0;
  int total_iterations = 0;
  for (int f = 0; f < kFrames; ++f) {
    const double t = static_cast<double>(f) / (kFrames - 1);
    Pose sa, sb;
    BlendPoses(a0, a1, t, &sa);
    BlendPoses(b0, b1, t, &sb);
    const std::array<CharacterTargets, 2> targets = {
        testing::TargetsFromPose(a.skeleton, sa, {}),
        testing::TargetsFromPose(b.skeleton, sb, {})};
    const double cpu0 = CpuMs();
    const auto start = std::chrono::steady_clock::now();
    const IkSummary s = ik.Solve(constraints, targets, &poses);
    const double wall_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
            .count();
    const double ms = CpuMs() - cpu0;
    if (f > 0) {  // frame 0 is the cold start
      total_ms += ms;
      max_ms = std::max(max_ms, ms);
      total_iterations += s.iterations;
    }
    if (f < 3 || f == kFrames - 1) {
      std::printf("  frame %2d: %2d iterations, cost %.4g -> %.4g, %s, cpu %.2f ms (wall %.2f)\n",
                  f, s.iterations, s.initial_cost, s.final_cost,
                  s.converged ? "converged" : "cap", ms, wall_ms);
    }
  }
  std::printf("  %s: %d unknowns, %d constraints, frames 1..%d: cpu mean %.2f ms, max %.2f ms, "
              "mean %.1f iterations\n", freeze_fingers ? "fingers frozen" : "all joints",
              ik.num_parameters(), num_constraints, kFrames - 1, total_ms / (kFrames - 1), max_ms,
              static_cast<double>(total_iterations) / (kFrames - 1));

  // Convergence profile of the last frame: the cost reached with an iteration cap of 1..6.
  {
    Pose sa, sb;
    BlendPoses(a0, a1, 0.5, &sa);
    BlendPoses(b0, b1, 0.5, &sb);
    const std::array<CharacterTargets, 2> targets = {
        testing::TargetsFromPose(a.skeleton, sa, {}),
        testing::TargetsFromPose(b.skeleton, sb, {})};
    std::printf("  cost after k iterations from the last frame's solution:");
    for (int cap = 1; cap <= 6; ++cap) {
      LmOptions lm = options.lm;
      lm.max_iterations = cap;
      ik.set_lm_options(lm);
      std::array<Pose, 2> p = poses;
      const IkSummary s = ik.Solve(constraints, targets, &p);
      if (cap == 1) std::printf(" (start %.6f)", s.initial_cost);
      std::printf(" %d:%.6f", cap, s.final_cost);
    }
    std::printf("\n");
    ik.set_lm_options(options.lm);
  }

  // Breakdown: one linearisation (Jacobian + J^T J) against one Cholesky of the same size.
  const int kReps = 20;
  const std::array<CharacterTargets, 2> targets = {testing::TargetsFromPose(a.skeleton, a1, {}),
                                                   testing::TargetsFromPose(b.skeleton, b1, {})};
  double start = CpuMs();
  for (int r = 0; r < kReps; ++r) ik.Evaluate(constraints, targets, poses, nullptr, true);
  const double lin_ms = (CpuMs() - start) / kReps;
  Eigen::MatrixXd H = ik.normal_equations().H;
  H.diagonal().array() += 1e-3;
  Eigen::LLT<Eigen::MatrixXd> llt(H.rows());
  start = CpuMs();
  for (int r = 0; r < kReps; ++r) llt.compute(H);
  const double llt_ms = (CpuMs() - start) / kReps;
  std::printf("  per iteration (cpu): linearise %.3f ms, Cholesky %.3f ms\n", lin_ms, llt_ms);
}

TEST(IkTiming, FiveHundredConstraintsAllJoints) { RunSequence(false, 500); }
TEST(IkTiming, FiveHundredConstraintsFingersFrozen) { RunSequence(true, 500); }
TEST(IkTiming, HundredConstraintsFingersFrozen) { RunSequence(true, 100); }

}  // namespace
}  // namespace aura::ik
