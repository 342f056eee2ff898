// Known-answer tests of the LM solve.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "core/ik/so3.h"
#include "core/ik/two_character_ik.h"
#include "tests/ik/test_character.h"

namespace aura::ik {
namespace {

using testing::MakeTestCharacter;
using testing::TestCharacter;

EnergyWeights None() { return EnergyWeights{0, 0, 0, 0, 0, 0}; }

std::array<Pose, 2> RestPoses(const TestCharacter& a, const TestCharacter& b) {
  return {Pose::Rest(a.skeleton), Pose::Rest(b.skeleton)};
}

TEST(IkSolver, TwoBoneArmReachesAReachableTarget) {
  const TestCharacter a = MakeTestCharacter(1.0), b = MakeTestCharacter(1.0);
  IkOptions options;
  for (auto& joints : options.optimize_joint) joints.fill(false);
  options.optimize_joint[0][kLeftShoulder] = options.optimize_joint[0][kLeftElbow] = true;
  options.optimize_root_translation = {false, false};
  options.weights = None();
  options.weights.contact = 1;
  options.lm.max_iterations = 50;
  TwoCharacterIk ik(a.View(), b.View(), options);
  ASSERT_EQ(ik.num_parameters(), 6);

  // The target: where a known arm pose puts the wrist.
  Pose known = Pose::Rest(a.skeleton);
  known.local_rotations[kLeftShoulder] = ExpQuaternion(Eigen::Vector3d(0.3, -0.5, 0.6));
  known.local_rotations[kLeftElbow] = ExpQuaternion(Eigen::Vector3d(0, -0.9, 0.2));
  JointTransforms fk;
  ForwardKinematics(a.skeleton, known, &fk);
  std::array<CharacterTargets, 2> targets;
  targets[0].positions[0] = PositionTarget{kLeftWrist, fk.world_position[kLeftWrist], 1.0};
  targets[0].num_positions = 1;

  std::array<Pose, 2> poses = RestPoses(a, b);
  const IkSummary s = ik.Solve({}, targets, &poses);
  std::printf("  arm: %d iterations (%d accepted, termination %d), cost %.3g -> %.3g\n",
              s.iterations, s.accepted_steps, static_cast<int>(s.termination), s.initial_cost,
              s.final_cost);
  EXPECT_TRUE(s.converged);
  EXPECT_GT(s.initial_cost, 1e-3);
  EXPECT_LT(s.final_cost, 1e-14);
  ForwardKinematics(a.skeleton, poses[0], &fk);
  EXPECT_LT((fk.world_position[kLeftWrist] - targets[0].positions[0].position).norm(), 1e-7);
}

TEST(IkSolver, DirectionsAloneRecoverAKnownPoseFromRest) {
  const TestCharacter a = MakeTestCharacter(1.0), b = MakeTestCharacter(0.8);
  IkOptions options;
  options.weights = None();
  options.weights.direction = 1;
  options.lm.max_iterations = 100;
  TwoCharacterIk ik(a.View(), b.View(), options);
  std::mt19937 rng(11);
  const std::array<Pose, 2> known = {testing::RandomPose(&rng, {0, 0.95, 0}, 0.5),
                                     testing::RandomPose(&rng, {0.5, 0.8, 0}, 0.5)};
  std::array<CharacterTargets, 2> targets;
  for (int c = 0; c < 2; ++c) {
    const Skeleton& s = c == 0 ? a.skeleton : b.skeleton;
    targets[c].directions = DirectionTargetsFromPose(s, known[c], options.directions);
  }
  std::array<Pose, 2> poses = RestPoses(a, b);
  const IkSummary s = ik.Solve({}, targets, &poses);
  std::printf("  directions: %d iterations, cost %.3g -> %.3g\n", s.iterations,
              s.initial_cost, s.final_cost);
  EXPECT_TRUE(s.converged);
  EXPECT_LT(s.final_cost, 1e-14);
  for (int c = 0; c < 2; ++c) {
    const Skeleton& sk = c == 0 ? a.skeleton : b.skeleton;
    const DirectionTargets got = DirectionTargetsFromPose(sk, poses[c], options.directions);
    for (int i = 0; i < ik.direction_set(c).size; ++i) {
      EXPECT_LT((got.d[i] - targets[c].directions.d[i]).norm(), 1e-7) << c << " " << i;
    }
  }
}

TEST(IkSolver, JointAnglesAtTheTargetHaveZeroCostAndGradient) {
  const TestCharacter a = MakeTestCharacter(1.0), b = MakeTestCharacter(0.9);
  IkOptions options;
  options.weights = None();
  options.weights.joint_angle = 1;
  TwoCharacterIk ik(a.View(), b.View(), options);
  std::mt19937 rng(2);
  const std::array<Pose, 2> poses = {testing::RandomPose(&rng, {0, 1, 0}, 1.0),
                                     testing::RandomPose(&rng, {1, 1, 0}, 1.0)};
  std::array<CharacterTargets, 2> targets;
  targets[0].joint_angles = poses[0];
  targets[1].joint_angles = poses[1];
  const EnergyCosts e = ik.Evaluate({}, targets, poses, nullptr, true);
  EXPECT_LT(e.joint_angle, 1e-24);
  EXPECT_LT(ik.normal_equations().g.lpNorm<Eigen::Infinity>(), 1e-12);
  std::array<Pose, 2> solved = poses;
  const IkSummary s = ik.Solve({}, targets, &solved);
  EXPECT_EQ(s.iterations, 0);
  EXPECT_TRUE(s.converged);
}

// The full problem: two characters of different sizes, random source poses, interaction
// constraints. Returns the inputs.
struct FullProblem {
  TestCharacter a = MakeTestCharacter(1.0), b = MakeTestCharacter(0.85);
  std::vector<InteractionConstraint> constraints;
  std::array<CharacterTargets, 2> targets;
  std::array<Pose, 2> start;
  FullProblem() {
    std::mt19937 rng(21);
    const Pose sa = testing::RandomPose(&rng, {0, 0.95, 0}, 0.5);
    const Pose sb = testing::RandomPose(&rng, {0.4, 0.8, 0.2}, 0.5);
    targets = {testing::TargetsFromPose(a.skeleton, sa, {}),
               testing::TargetsFromPose(b.skeleton, sb, {})};
    constraints = testing::RandomConstraints(a, b, 60, &rng);
    start = {sa, sb};
  }
};

TEST(IkSolver, FullProblemLowersTheCostAndReportsEveryEnergy) {
  FullProblem p;
  TwoCharacterIk ik(p.a.View(), p.b.View());
  std::array<Pose, 2> poses = p.start;
  const IkSummary s = ik.Solve(p.constraints, p.targets, &poses);
  const EnergyCosts& e = s.final_energies;
  std::printf("  full: %d iterations (%d accepted), cost %.4g -> %.4g; Es %.3g Ed %.3g Eb %.3g "
              "Eg %.3g Et %.3g\n", s.iterations, s.accepted_steps, s.initial_cost,
              s.final_cost, e.interaction, e.direction, e.root, e.contact, e.joint_angle);
  EXPECT_LT(s.final_cost, s.initial_cost);  // random constraints contradict each other
  EXPECT_NEAR(s.initial_energies.Total(), s.initial_cost, 1e-12 * s.initial_cost);
  EXPECT_NEAR(e.Total(), s.final_cost, 1e-12 * s.initial_cost);
  EXPECT_LT(e.interaction, s.initial_energies.interaction);
}

// The solver stops once a step gains less than function_tolerance (1e-6) of the cost, so a
// warm start from its answer may still creep a few steps along a flat valley, but no more
// than a few, and it never loses what was found. The 60 random constraints contradict each
// other: weighted in the position unit of ik_types.h they leave a valley so flat that the
// relative-gain test may stop anywhere along it (144 iterations cold, then 141 more from the
// answer), so the position energies are weighted here as in a 10 cm unit, where the valley
// has a bottom to find.
TEST(IkSolver, WarmStartFromTheSolutionTakesFewIterations) {
  FullProblem p;
  const double decimetres = (kPositionEnergyUnitM / 0.1) * (kPositionEnergyUnitM / 0.1);
  for (InteractionConstraint& c : p.constraints) c.weight *= decimetres;
  IkOptions options;
  options.lm.max_iterations = 200;
  options.weights.root *= decimetres;
  options.weights.contact *= decimetres;
  TwoCharacterIk ik(p.a.View(), p.b.View(), options);
  std::array<Pose, 2> poses = p.start;
  const IkSummary first = ik.Solve(p.constraints, p.targets, &poses);
  ASSERT_TRUE(first.converged);
  const IkSummary again = ik.Solve(p.constraints, p.targets, &poses);
  std::printf("  cold: %d iterations; warm from the solution: %d iterations\n",
              first.iterations, again.iterations);
  EXPECT_LE(again.iterations, 10);
  EXPECT_LT(again.iterations, first.iterations / 4);
  EXPECT_TRUE(again.converged);
  EXPECT_LE(again.final_cost, first.final_cost);
  EXPECT_NEAR(again.final_cost, first.final_cost, 1e-5 * first.final_cost);
}

TEST(IkSolver, SmoothnessPullsTowardThePreviousFrame) {
  FullProblem p;
  TwoCharacterIk ik(p.a.View(), p.b.View());
  std::array<Pose, 2> free_poses = p.start, smooth_poses = p.start;
  const std::array<Pose, 2> previous = {Pose::Rest(p.a.skeleton), Pose::Rest(p.b.skeleton)};
  ik.Solve(p.constraints, p.targets, &free_poses);
  EnergyWeights w;
  w.smoothness = 10;
  ik.set_weights(w);
  const IkSummary s = ik.Solve(p.constraints, p.targets, &smooth_poses, &previous);
  EXPECT_GT(s.final_energies.smoothness, 0);
  const double d_free = (free_poses[0].root_position - previous[0].root_position).norm();
  const double d_smooth = (smooth_poses[0].root_position - previous[0].root_position).norm();
  EXPECT_LT(d_smooth, d_free);
}

TEST(IkSolver, InvalidConstraintIsRejected) {
  FullProblem p;
  TwoCharacterIk ik(p.a.View(), p.b.View());
  p.constraints[3].partner_tet = 1 << 20;
  std::array<Pose, 2> poses = p.start;
  const IkSummary s = ik.Solve(p.constraints, p.targets, &poses);
  EXPECT_EQ(s.termination, IkTermination::kInvalidInput);
  EXPECT_FALSE(s.converged);
  EXPECT_EQ(poses[0].root_position, p.start[0].root_position);
}

}  // namespace
}  // namespace aura::ik
