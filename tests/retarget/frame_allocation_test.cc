// RetargetSession::Process allocates nothing per frame in the steady state (retarget_session.h),
// proven on the real path: an authored hug (core/scene) on the built cast, whole frames through
// Process with the options a user gets, counting every heap allocation of the process
// (tests/common/heap_counter.h: operator new, the malloc family and TBB's own allocator) per
// frame after a short warm-up.
#include <gtest/gtest.h>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>

#include "core/retarget/retarget_session.h"
#include "tests/common/heap_counter.h"
#include "tests/retarget/cast_fixture.h"
#include "tests/scene/test_scenes.h"

namespace aura {
namespace {

using scene::AuthoredScene;
using scene::SceneKind;

using testing_retarget::Character;

// The hug is the suite's (tests/scene/test_scenes.h); the sources are the actors it was
// authored on. The first frames may allocate: TBB's worker threads and task pools, and the
// collision's temporal coherence filling its buffers as the hands arrive.
constexpr int kWarmUpFrames = 3;

// Heap allocations of one frame: TBB's task pool, and the rest.
struct FrameAllocations {
  long tbb = 0, other = 0;
};

// Heap allocations of each frame of the hug retargeted onto tall + heavy, after the warm-up.
std::vector<FrameAllocations> AllocationsPerFrame(const SessionOptions& options, int* points) {
  const AuthoredScene& scene = testing_scene::TestScene(SceneKind::kHug);
  auto session = RetargetSession::Create({Character("average_man"), Character("average_woman")},
                                         {Character("tall"), Character("heavy")}, options);
  EXPECT_TRUE(session.ok()) << session.status();
  std::vector<FrameAllocations> per_frame;
  if (!session.ok() || scene.poses[0].empty()) return per_frame;
  const int frames = static_cast<int>(scene.poses[0].size());
  per_frame.reserve(frames);
  *points = 0;
  std::array<Pose, 2> poses;
  for (int f = 0; f < frames; ++f) {
    poses = {scene.poses[0][f], scene.poses[1][f]};
    const testing_heap::AllocationCounter allocations;
    const FrameResult& r = (*session)->Process(poses);
    const FrameAllocations n{allocations.tbb_count(), allocations.non_tbb_count()};
    *points += r.interaction_points;
    if (f >= kWarmUpFrames) per_frame.push_back(n);
  }
  return per_frame;
}

void ExpectNoAllocation(const std::vector<FrameAllocations>& per_frame) {
  ASSERT_FALSE(per_frame.empty());
  long tbb = 0;
  size_t worst = 0;
  for (size_t f = 0; f < per_frame.size(); ++f) {
    tbb += per_frame[f].tbb;
    if (per_frame[f].other > per_frame[worst].other) worst = f;
  }
  EXPECT_EQ(per_frame[worst].other, 0)
      << "frame " << kWarmUpFrames + worst << " of " << kWarmUpFrames + per_frame.size()
      << " allocated " << per_frame[worst].other << " times";
  EXPECT_TRUE(testing_heap::TbbPoolSettled(tbb, static_cast<long>(per_frame.size())))
      << tbb << " TBB allocations in " << per_frame.size() << " frames";
}

// The counter sees TBB's own allocations (made inside libtbb, which would reach tbbmalloc
// rather than malloc): a new arena and its first parallel_for allocate there.
TEST(FrameAllocation, CounterSeesTbbAllocations) {
  const long tbb_before = testing_heap::TbbAllocations();
  const testing_heap::AllocationCounter allocations;
  std::atomic<int> sum{0};
  tbb::task_arena arena(2);
  arena.execute([&] { tbb::parallel_for(0, 1000, [&](int i) { sum += i; }); });
  EXPECT_GT(testing_heap::TbbAllocations(), tbb_before);
  EXPECT_GT(allocations.count(), 0);
  EXPECT_EQ(sum.load(), 999 * 1000 / 2);
}

TEST(FrameAllocation, HugFramesAllocateNothingWithDefaultOptions) {
  int points = 0;
  const std::vector<FrameAllocations> per_frame = AllocationsPerFrame(SessionOptions{}, &points);
  EXPECT_GT(points, 1000);  // the hug really interacts
  ExpectNoAllocation(per_frame);
}

TEST(FrameAllocation, HugFramesAllocateNothingWithThePenetrationGuard) {
  SessionOptions options;
  options.guard_rounds = 2;
  int points = 0;
  const std::vector<FrameAllocations> per_frame = AllocationsPerFrame(options, &points);
  EXPECT_GT(points, 1000);
  ExpectNoAllocation(per_frame);
}

}  // namespace
}  // namespace aura
