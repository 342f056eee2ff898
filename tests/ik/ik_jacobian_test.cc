// Every analytic Jacobian of the IK energies against central finite differences of the same
// weighted residuals, through the increments of ik_variables.h (R <- R Exp(delta)).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "core/ik/ik_variables.h"
#include "core/ik/two_character_ik.h"
#include "tests/ik/test_character.h"

namespace aura::ik {
namespace {

using testing::MakeTestCharacter;
using testing::TestCharacter;

struct Fixture {
  TestCharacter a = MakeTestCharacter(1.0);
  TestCharacter b = MakeTestCharacter(0.85);
  std::array<Pose, 2> poses;
  std::array<CharacterTargets, 2> targets;
  std::array<Pose, 2> previous;

  Fixture() {
    std::mt19937 rng(7);
    poses = {testing::RandomPose(&rng, {0, 0.95, 0}, 0.6),
             testing::RandomPose(&rng, {0.3, 0.8, 0.4}, 0.6)};
    const std::array<Pose, 2> source = {testing::RandomPose(&rng, {0, 0.9, 0}, 0.6),
                                        testing::RandomPose(&rng, {0.3, 0.85, 0.4}, 0.6)};
    previous = {testing::RandomPose(&rng, {0, 0.95, 0}, 0.6),
                testing::RandomPose(&rng, {0.3, 0.8, 0.4}, 0.6)};
    const DirectionOptions options;
    targets = {testing::TargetsFromPose(a.skeleton, source[0], options),
               testing::TargetsFromPose(b.skeleton, source[1], options)};
  }
};

// Max |J_analytic - J_fd| / max(1, max |J|) for the energy selected by `weights`.
double JacobianError(Fixture& f, const EnergyWeights& weights,
                     std::span<const InteractionConstraint> constraints,
                     IkOptions options = {}) {
  options.weights = weights;
  TwoCharacterIk ik(f.a.View(), f.b.View(), options);
  JacobianRecorder analytic;
  ik.Evaluate(constraints, f.targets, f.poses, &f.previous, true, &analytic);
  const int n = ik.num_parameters();
  const int m = static_cast<int>(analytic.residuals.size());
  EXPECT_GT(m, 0);
  Eigen::MatrixXd J(m, n), J_fd(m, n);
  for (int i = 0; i < m; ++i) J.row(i) = analytic.rows[i];
  const double h = 1e-6;
  for (int k = 0; k < n; ++k) {
    Eigen::VectorXd delta = Eigen::VectorXd::Zero(n);
    std::array<Pose, 2> plus = f.poses, minus = f.poses;
    delta(k) = h;
    ApplyIncrement(ik.layout(), delta, &plus);
    delta(k) = -h;
    ApplyIncrement(ik.layout(), delta, &minus);
    JacobianRecorder rp, rm;
    ik.Evaluate(constraints, f.targets, plus, &f.previous, true, &rp);
    ik.Evaluate(constraints, f.targets, minus, &f.previous, true, &rm);
    for (int i = 0; i < m; ++i) J_fd(i, k) = (rp.residuals[i] - rm.residuals[i]) / (2 * h);
  }
  const double scale = J.cwiseAbs().maxCoeff();
  EXPECT_GT(scale, 1e-3);  // a non-trivial Jacobian
  const double error = (J - J_fd).cwiseAbs().maxCoeff() / std::max(1.0, scale);
  std::printf("  %d residuals x %d unknowns, max |J| %.3g, relative error %.2e\n", m, n, scale,
              error);
  return error;
}

EnergyWeights Only(double EnergyWeights::*member) {
  EnergyWeights w{0, 0, 0, 0, 0, 0};
  w.*member = 1.0;
  return w;
}

TEST(IkJacobian, InteractionAcrossCharactersWithSeveralInfluences) {
  Fixture f;
  std::vector<InteractionConstraint> c(2);
  // x on A (3 influences: vertex k = 2 of its bone), p in B's aura, and the reverse.
  c[0] = {0, f.a.first_vertex_of_bone[kLeftElbow] + 2, f.b.first_tet_of_bone[kSpine3] + 1,
          Eigen::Vector4d(0.1, 0.2, 0.3, 0.4), 0.7};
  c[1] = {1, f.b.first_vertex_of_bone[kRightKnee] + 3, f.a.first_tet_of_bone[kLeftHip],
          Eigen::Vector4d(0.4, 0.3, 0.2, 0.1), 1.3};
  EXPECT_LT(JacobianError(f, Only(&EnergyWeights::interaction), c), 1e-6);
}

TEST(IkJacobian, InteractionDeepInTheFingerChains) {
  Fixture f;
  std::vector<InteractionConstraint> c(2);
  c[0] = {0, f.a.first_vertex_of_bone[kLeftIndex3] + 2, f.b.first_tet_of_bone[kRightThumb3] + 2,
          Eigen::Vector4d(0.25, 0.25, 0.25, 0.25), 1.0};
  c[1] = {1, f.b.first_vertex_of_bone[kRightPinky2] + 1, f.a.first_tet_of_bone[kLeftRing3] + 3,
          Eigen::Vector4d(0.7, 0.1, 0.1, 0.1), 1.0};
  EXPECT_LT(JacobianError(f, Only(&EnergyWeights::interaction), c), 1e-6);
}

TEST(IkJacobian, InteractionManyRandomConstraints) {
  Fixture f;
  std::mt19937 rng(3);
  const auto c = testing::RandomConstraints(f.a, f.b, 40, &rng);
  EXPECT_LT(JacobianError(f, Only(&EnergyWeights::interaction), c), 1e-6);
}

// p_t - x of constraint c at the fixture's poses, from its recorded residual.
Eigen::Vector3d TwoSidedResidual(Fixture& f, InteractionConstraint c) {
  c.normal.setZero();
  c.weight = 1;
  IkOptions options;
  options.weights = Only(&EnergyWeights::interaction);
  TwoCharacterIk ik(f.a.View(), f.b.View(), options);
  JacobianRecorder rec;
  const std::array<InteractionConstraint, 1> one = {c};
  ik.Evaluate(one, f.targets, f.poses, &f.previous, true, &rec);
  return Eigen::Vector3d(rec.residuals[0], rec.residuals[1], rec.residuals[2]) /
         std::sqrt(kPositionEnergyScale);
}

// Makes every `every`-th constraint one-sided, with a normal tilted from p_t - x: x then lies
// below its point along the normal (the constraint is active) or, with below = false, above
// it (inactive).
void MakeOneSided(Fixture& f, std::vector<InteractionConstraint>* c, int every, bool below) {
  for (size_t i = 0; i < c->size(); i += every) {
    const Eigen::Vector3d r = TwoSidedResidual(f, (*c)[i]);
    const Eigen::Vector3d tilt = r.unitOrthogonal() * 0.7 * r.norm();
    (*c)[i].normal = ((below ? r : -r) + tilt).normalized();
  }
}

TEST(IkJacobian, OneSidedInteractionBelowItsPoint) {
  Fixture f;
  std::mt19937 rng(11);
  auto c = testing::RandomConstraints(f.a, f.b, 12, &rng);
  MakeOneSided(f, &c, 1, true);
  EXPECT_LT(JacobianError(f, Only(&EnergyWeights::interaction), c), 1e-6);
}

// Cost lambda w (n . (p_t - x))^2 below the point, nothing above it.
TEST(IkJacobian, OneSidedInteractionCostsOnlyTheDepthBelowItsPoint) {
  Fixture f;
  std::mt19937 rng(12);
  const auto random = testing::RandomConstraints(f.a, f.b, 2, &rng);
  IkOptions options;
  options.weights = Only(&EnergyWeights::interaction);
  TwoCharacterIk ik(f.a.View(), f.b.View(), options);
  for (const bool below : {true, false}) {
    auto c = random;
    MakeOneSided(f, &c, 1, below);
    double expected = 0;
    for (const InteractionConstraint& k : c) {
      const double depth = k.normal.dot(TwoSidedResidual(f, k));
      EXPECT_EQ(depth > 0, below);
      if (below) expected += kPositionEnergyScale * k.weight * depth * depth;
    }
    JacobianRecorder rec;
    const EnergyCosts e = ik.Evaluate(c, f.targets, f.poses, &f.previous, true, &rec);
    EXPECT_NEAR(e.interaction, expected, 1e-12 * std::max(1.0, expected));
    EXPECT_EQ(rec.residuals.size(), below ? 3 * c.size() : 0u);
  }
}

TEST(IkJacobian, Direction) {
  Fixture f;
  EXPECT_LT(JacobianError(f, Only(&EnergyWeights::direction), {}), 1e-6);
}

TEST(IkJacobian, Root) {
  Fixture f;
  EXPECT_LT(JacobianError(f, Only(&EnergyWeights::root), {}), 1e-6);
}

TEST(IkJacobian, ContactIncludingAFingertipTarget) {
  Fixture f;
  f.targets[1].positions[f.targets[1].num_positions++] =
      PositionTarget{kRightMiddle3, Eigen::Vector3d(0.5, 1.2, 0.3), 0.5};
  EXPECT_LT(JacobianError(f, Only(&EnergyWeights::contact), {}), 1e-6);
}

TEST(IkJacobian, JointAngle) {
  Fixture f;
  EXPECT_LT(JacobianError(f, Only(&EnergyWeights::joint_angle), {}), 1e-6);
}

TEST(IkJacobian, JointAngleNearTheTarget) {
  Fixture f;  // Small-angle branch of Jr^-1: target a hair away from the pose.
  for (int c = 0; c < 2; ++c) {
    f.targets[c].joint_angles = f.poses[c];
    f.targets[c].joint_angles.local_rotations[5] =
        f.poses[c].local_rotations[5] * Eigen::Quaterniond(Eigen::AngleAxisd(1e-5, Eigen::Vector3d::UnitX()));
  }
  EXPECT_LT(JacobianError(f, Only(&EnergyWeights::joint_angle), {}), 1e-6);
}

TEST(IkJacobian, Smoothness) {
  Fixture f;
  EXPECT_LT(JacobianError(f, Only(&EnergyWeights::smoothness), {}), 1e-6);
}

TEST(IkJacobian, AllEnergiesWithFrozenJoints) {
  Fixture f;
  std::mt19937 rng(5);
  const auto c = testing::RandomConstraints(f.a, f.b, 10, &rng);
  IkOptions options;
  for (int j = kLeftIndex1; j < kNumJoints; ++j) options.optimize_joint[0][j] = false;
  options.optimize_root_translation[1] = false;
  EXPECT_EQ(TwoCharacterIk(f.a.View(), f.b.View(), options).num_parameters(),
            3 + 3 * 22 + 3 * 52);
  EXPECT_LT(JacobianError(f, EnergyWeights{1, 1, 1, 1, 1, 1}, c, options), 1e-6);
}

// The assembled normal equations (block-structured products, rigid-chain moments of Es,
// world-to-local mapping in Finish) equal J^T J and J^T r of the dense recorded Jacobian.
// one_sided_every > 0: every such constraint is one-sided and active (MakeOneSided).
void ExpectNormalEquationsEqualDenseProducts(int num_constraints, const IkOptions& options,
                                             unsigned seed, int one_sided_every = 0) {
  Fixture f;
  std::mt19937 rng(seed);
  auto c = testing::RandomConstraints(f.a, f.b, num_constraints, &rng);
  if (one_sided_every > 0) MakeOneSided(f, &c, one_sided_every, true);
  TwoCharacterIk ik(f.a.View(), f.b.View(), options);
  JacobianRecorder rec;
  const EnergyCosts e = ik.Evaluate(c, f.targets, f.poses, &f.previous, true, &rec);
  const int n = ik.num_parameters(), m = static_cast<int>(rec.residuals.size());
  Eigen::MatrixXd J(m, n);
  Eigen::VectorXd r(m);
  for (int i = 0; i < m; ++i) {
    J.row(i) = rec.rows[i];
    r(i) = rec.residuals[i];
  }
  const Eigen::MatrixXd JtJ = J.transpose() * J;
  const Eigen::MatrixXd H = ik.normal_equations().H;
  const Eigen::MatrixXd diff = (JtJ - H).triangularView<Eigen::Lower>();
  const double scale = std::max(1.0, JtJ.cwiseAbs().maxCoeff());
  std::printf("  %d constraints, %d unknowns: max |H - J^T J| / max |J^T J| = %.2e\n",
              num_constraints, n, diff.cwiseAbs().maxCoeff() / scale);
  EXPECT_LT(diff.cwiseAbs().maxCoeff(), 1e-12 * scale);
  EXPECT_LT((J.transpose() * r - ik.normal_equations().g).cwiseAbs().maxCoeff(),
            1e-12 * std::max(1.0, (J.transpose() * r).cwiseAbs().maxCoeff()));
  EXPECT_NEAR(r.squaredNorm(), e.Total(), 1e-12 * e.Total());
}

TEST(IkJacobian, NormalEquationsEqualDenseProducts) {
  IkOptions options;
  options.weights = EnergyWeights{3, 1, 0.3, 0.5, 0.1, 0.2};
  options.optimize_joint[1][kHead] = false;  // a hole in the layout
  ExpectNormalEquationsEqualDenseProducts(30, options, 8);
}

// One-sided constraints (general blocks, outside the moments) among two-sided ones.
TEST(IkJacobian, NormalEquationsEqualDenseProductsWithOneSidedConstraints) {
  IkOptions options;
  options.weights = EnergyWeights{3, 1, 0.3, 0.5, 0.1, 0.2};
  ExpectNormalEquationsEqualDenseProducts(30, options, 10, 3);
}

// Many constraints share rigid chains (the moments' buckets fill up), frozen fingers cut
// chains short, and one character has no root translation.
TEST(IkJacobian, NormalEquationsEqualDenseProductsWithManyConstraintsAndFrozenJoints) {
  IkOptions options;
  options.weights = EnergyWeights{3, 1, 0.3, 0.5, 0.1, 0};
  for (auto& character : options.optimize_joint) {
    for (int j = kLeftIndex1; j < kNumJoints; ++j) character[j] = false;
  }
  options.optimize_joint[0][kSpine2] = false;  // an lca that is not a variable
  options.optimize_root_translation[0] = false;
  ExpectNormalEquationsEqualDenseProducts(400, options, 9);
}

}  // namespace
}  // namespace aura::ik
