// Solve allocates nothing in the steady state (STYLE.md, as Ceres TinySolver's test).
//
// Two independent guards around a second Solve:
//  1. Eigen's runtime guard: EIGEN_RUNTIME_NO_MALLOC is defined here, in this translation unit
//     only, before any Eigen include, with set_is_malloc_allowed(false). Eigen reports a
//     forbidden allocation through eigen_assert, which Release (NDEBUG) compiles out, so this
//     TU redefines eigen_assert to count failures. The guard only sees Eigen code compiled in
//     this TU (inline code of our headers), not code compiled into libaura_ik.a.
//  2. So the library itself is checked by counting every heap allocation of the process while
//     armed: this test binary interposes malloc/calloc/realloc/free (glibc supports replacing
//     them; each forwards to __libc_*). operator new and Eigen's aligned_malloc both end in
//     malloc. Not under AddressSanitizer, which owns malloc.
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
#include "tests/ik/test_character.h"

#if defined(__SANITIZE_ADDRESS__)
#define AURA_COUNT_MALLOC 0
#else
#define AURA_COUNT_MALLOC 1
#endif

namespace {
bool g_armed = false;
long g_allocations = 0;
}  // namespace

#if AURA_COUNT_MALLOC
extern "C" {
void* __libc_malloc(size_t);
void* __libc_calloc(size_t, size_t);
void* __libc_realloc(void*, size_t);
void __libc_free(void*);
void* malloc(size_t n) {
  if (g_armed) ++g_allocations;
  return __libc_malloc(n);
}
void* calloc(size_t n, size_t s) {
  if (g_armed) ++g_allocations;
  return __libc_calloc(n, s);
}
void* realloc(void* p, size_t n) {
  if (g_armed) ++g_allocations;
  return __libc_realloc(p, n);
}
void free(void* p) { __libc_free(p); }
}
#endif

namespace aura::ik {
namespace {

struct Guard {
  Guard() {
    aura_eigen_assert_failures = 0;
    g_allocations = 0;
    Eigen::internal::set_is_malloc_allowed(false);
    g_armed = true;
  }
  ~Guard() {
    g_armed = false;
    Eigen::internal::set_is_malloc_allowed(true);
  }
};

TEST(IkNoAlloc, GuardsAreLive) {
  long allocations = 0;
  int failures = 0;
  {
    Guard guard;
    Eigen::MatrixXd m(20, 20);  // a deliberate allocation
    m.setZero();
    allocations = g_allocations;
    failures = aura_eigen_assert_failures;
  }
  EXPECT_GE(failures, 1);
  if (AURA_COUNT_MALLOC) {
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
    allocations = g_allocations;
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
