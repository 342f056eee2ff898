// Solve allocates nothing in the steady state (as Ceres TinySolver's test proves), counted
// by the heap counter of tests/common around a second Solve: every heap allocation of the
// process (operator new always; the malloc family, where Eigen's allocations end, except under
// AddressSanitizer), in every build type. Eigen is configured alike in every target (no
// EIGEN_RUNTIME_NO_MALLOC, whose guard Release compiles out anyway).
#include <Eigen/Core>
#include <gtest/gtest.h>

#include <cstddef>
#include <random>

#include "core/ik/two_character_ik.h"
#include "tests/common/heap_counter.h"
#include "tests/ik/test_character.h"

namespace aura::ik {
namespace {

TEST(IkNoAlloc, CounterSeesEigenAllocations) {
  if (!testing_heap::CountsMalloc()) GTEST_SKIP() << "the malloc family is not counted here";
  const testing_heap::AllocationCounter allocations;
  Eigen::MatrixXd m(20, 20);  // a deliberate allocation
  m.setZero();
  EXPECT_GE(allocations.count(), 1);
  EXPECT_EQ(m.sum(), 0.0);
}

TEST(IkNoAlloc, SecondSolveAllocatesNothing) {
  const testing::TestCharacter a = testing::MakeTestCharacter(1.0);
  const testing::TestCharacter b = testing::MakeTestCharacter(0.85);
  std::mt19937 rng(4);
  const auto constraints = testing::RandomConstraints(a, b, 200, &rng);
  IkOptions options;
  options.weights.smoothness = 0.1;  // exercise every energy
  TwoCharacterIk ik(a.View(), b.View(), options);
  const Pose sa = testing::RandomPose(&rng, {0, 0.95, 0}, 0.5);
  const Pose sb = testing::RandomPose(&rng, {0.4, 0.8, 0.2}, 0.5);
  std::array<CharacterTargets, 2> targets = {testing::TargetsFromPose(a.skeleton, sa, {}),
                                             testing::TargetsFromPose(b.skeleton, sb, {})};
  std::array<Pose, 2> poses = {sa, sb};
  const std::array<Pose, 2> previous = poses;
  ik.Solve(constraints, targets, &poses, &previous);  // first frame

  // Second frame: new targets so that the solve really iterates.
  const Pose sa2 = testing::RandomPose(&rng, {0, 0.95, 0}, 0.5);
  targets[0] = testing::TargetsFromPose(a.skeleton, sa2, {});
  IkSummary s;
  const testing_heap::AllocationCounter allocations;
  s = ik.Solve(constraints, targets, &poses, &previous);
  const long n = allocations.count();
  EXPECT_GT(s.iterations, 0);
  EXPECT_EQ(n, 0) << s.iterations << " iterations, cost " << s.initial_cost << " -> "
                  << s.final_cost;
}

}  // namespace
}  // namespace aura::ik
