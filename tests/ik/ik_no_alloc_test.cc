// Solve allocates nothing in the steady state (STYLE.md, as Ceres TinySolver's test).
//
// Two independent guards around a second Solve:
//  1. Eigen's runtime guard: EIGEN_RUNTIME_NO_MALLOC is defined here, in this translation unit
//     only, before any Eigen include, with set_is_malloc_allowed(false). Eigen reports a
//     forbidden allocation through eigen_assert, which Release (NDEBUG) compiles out, so this
//     TU redefines eigen_assert to count failures. The guard only sees Eigen code compiled in
//     this TU (inline code of our headers), not code compiled into libaura_ik.a.
//  2. So the library itself is checked by counting every heap allocation of the process
//     during the solve (tests/common/heap_counter.h: operator new always, the malloc family
//     except under AddressSanitizer).
#define EIGEN_RUNTIME_NO_MALLOC
inline int aura_eigen_assert_failures = 0;
#define eigen_assert(x)                        \
  do {                                         \
    if (!(x)) ++::aura_eigen_assert_failures;  \
  } while (false)

#include <Eigen/Core>
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdio>
#include <random>

#include "core/ik/two_character_ik.h"
#include "tests/common/heap_counter.h"
#include "tests/ik/test_character.h"

namespace aura::ik {
namespace {

// Both guards armed for its lifetime; allocations() counts from its construction.
struct Guard {
  Guard() {
    aura_eigen_assert_failures = 0;
    Eigen::internal::set_is_malloc_allowed(false);
  }
  ~Guard() { Eigen::internal::set_is_malloc_allowed(true); }
  long allocations() const { return heap.count(); }
  testing_heap::AllocationCounter heap;
};

TEST(IkNoAlloc, GuardsAreLive) {
  long allocations = 0;
  int failures = 0;
  {
    Guard guard;
    Eigen::MatrixXd m(20, 20);  // a deliberate allocation
    m.setZero();
    allocations = guard.allocations();
    failures = aura_eigen_assert_failures;
  }
  EXPECT_GE(failures, 1);
  if (testing_heap::CountsMalloc()) {
    EXPECT_GE(allocations, 1);
  }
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
  long allocations = 0;
  int failures = 0;
  {
    Guard guard;
    s = ik.Solve(constraints, targets, &poses, &previous);
    allocations = guard.allocations();
    failures = aura_eigen_assert_failures;
  }
  std::printf("  guarded solve: %d iterations, cost %.4g -> %.4g, %ld heap allocations, %d "
              "Eigen guard failures\n", s.iterations, s.initial_cost, s.final_cost,
              allocations, failures);
  EXPECT_GT(s.iterations, 0);
  EXPECT_EQ(failures, 0);
  EXPECT_EQ(allocations, 0);
}

}  // namespace
}  // namespace aura::ik
