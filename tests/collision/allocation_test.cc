// The per-frame path (PoseCharacter x 2 + FindInteractionPoints) allocates nothing after the
// first frame. Two instruments, because each sees different allocations:
//  - the heap counter of tests/common (operator new: std::vector growth, TBB objects; and the
//    malloc family, which Eigen's aligned_malloc ends in);
//  - Eigen's own guard, set_is_malloc_allowed(false): the library is compiled with
//    EIGEN_RUNTIME_NO_MALLOC, so in a Debug build any Eigen heap allocation asserts (its
//    eigen_assert is compiled out in Release, where the heap counter stands in for it).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/collision/interaction_points.h"
#include "tests/collision/test_characters.h"
#include "tests/common/heap_counter.h"

namespace aura {
namespace {

using V3 = Eigen::Vector3d;

// The slabs' 1 cm grid is finer than the default query spacing: locate every vertex.
const QuerySpacing kEveryVertex{0, 0};

// Two facing slabs whose auras hold each other's skin: every skin vertex of both is an
// interaction point (the worst case for the narrow phase and the output).
struct FacingSlabs {
  CharacterModel model;
  PosedCharacter pa, pb;
  CollisionWorkspace ws;
  std::vector<InteractionPoint> points;
  double spacing;
  int n;

  FacingSlabs(int n_, int layers, double h)
      : model(testing_collision::MakeSlabCharacter(n_, layers, h)),
        pa(BuildCollisionModel(model, kEveryVertex)),
        pb(BuildCollisionModel(model, kEveryVertex)),
        spacing(h),
        n(n_) {}

  // Frame `f`: B is A turned over (180 degrees about X), its skin sheet at height
  // 0.55 x aura thickness, sliding a little each frame.
  void Frame(int f) {
    Pose a = Pose::Rest(model.body.skeleton);
    Pose b = a;
    b.local_rotations[kPelvis] = Eigen::AngleAxisd(std::numbers::pi, V3::UnitX());
    const double s = 0.3 * spacing * std::sin(0.7 * f);
    b.root_position = V3(0.37 * spacing + s, 0.55 * 3 * spacing, n * spacing + 0.41 * spacing);
    PoseCharacter(model, a, &pa);
    PoseCharacter(model, b, &pb);
    FindInteractionPoints(model, &pa, model, &pb, &ws, &points);
  }
};

TEST(AllocationTest, SteadyStateFramesAllocateNothing) {
  FacingSlabs s(40, 3, 0.01);
  s.Frame(0);  // the first frame may allocate (TBB threads, the hit buffers, `out`)
  s.Frame(1);
  ASSERT_GT(s.points.size(), 1000u);
  const testing_heap::AllocationCounter allocations;
  Eigen::internal::set_is_malloc_allowed(false);
  for (int f = 2; f < 40; ++f) s.Frame(f);
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_EQ(allocations.count(), 0);
  EXPECT_EQ(s.ws.stats.dropped_points, 0);
}

// Paper section 5's run-time stage on the largest synthetic case: printed, not asserted.
TEST(AllocationTest, FrameTimeOnTheLargestSyntheticCase) {
  FacingSlabs s(80, 3, 0.01);
  s.Frame(0);
  constexpr int kFrames = 30;
  double pose = 0, broad = 0, narrow = 0, output = 0;
  for (int f = 1; f <= kFrames; ++f) {
    s.Frame(f);
    pose += s.ws.stats.pose_s, broad += s.ws.stats.broad_phase_s;
    narrow += s.ws.stats.narrow_phase_s, output += s.ws.stats.output_s;
  }
  const double ms = 1e3 / kFrames;
  std::printf(
      "[collision] slab x2: %d aura verts, %d tets, %d skin verts each; %zu points/frame\n"
      "[collision] per frame: pose (both) %.3f ms, broad %.4f ms, narrow %.3f ms, output %.3f "
      "ms, total %.3f ms\n",
      s.pa.collision().num_aura_vertices, s.pa.collision().num_tets,
      s.pa.collision().num_skin_vertices, s.points.size(), pose * ms, broad * ms, narrow * ms,
      output * ms, (pose + broad + narrow + output) * ms);
  EXPECT_EQ(s.points.size(), 2u * 80 * 80);  // the sheets overlap on n x n vertices each way
}

}  // namespace
}  // namespace aura
