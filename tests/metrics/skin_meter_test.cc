#include "core/metrics/skin_meter.h"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cstdio>
#include <ctime>
#include <functional>
#include <vector>

#include "core/metrics/timing.h"
#include "tests/metrics/test_shapes.h"

namespace aura::metrics {
namespace {

using testing::Translated;
using testing::UvSphere;

// Source spheres touching pole to pole (258 contact vertices, see contact_preservation_test);
// the target pair overlaps by 3 cm, so each target pole is 3 cm inside the other sphere and
// every contact is kept.
TEST(SkinMeter, OneFrameGivesAllSkinFigures) {
  const TriMesh a = UvSphere(Eigen::Vector3d::Zero(), 0.5, 64, 64);
  const TriMesh b = UvSphere(Eigen::Vector3d(0, 0, 1.0), 0.5, 64, 64);
  SkinMeter meter(a, b, a, b);
  const SkinFrameFigures f =
      meter.Measure(a.V, b.V, a.V, Translated(b.V, Eigen::Vector3d(0, 0, -0.03)));
  EXPECT_NEAR(f.source_penetration.max_depth_m(), 0.0, 1e-9);
  EXPECT_NEAR(f.target_penetration.max_depth_m(), 0.03, 1e-3);
  EXPECT_EQ(f.contacts.source_contacts, 258);
  EXPECT_EQ(f.contacts.preserved, 258);
}

double ThreadCpuMs() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

// Mean wall-clock ms per call, and (cpu_ms) the calling thread's CPU ms per call: on a shared,
// overloaded machine the latter is the honest single-thread cost.
double MeanMs(int repeats, const std::function<void()>& work, double* cpu_ms = nullptr) {
  work();  // warm up: first-frame allocations
  Stopwatch watch;
  const double cpu0 = ThreadCpuMs();
  for (int i = 0; i < repeats; ++i) work();
  if (cpu_ms != nullptr) *cpu_ms = (ThreadCpuMs() - cpu0) / repeats;
  return watch.ElapsedMs() / repeats;
}

// Prints, does not assert: the machine is shared. Each pair: two 7,002-vertex (14,000-face)
// spheres of body-like radius 0.3 m (surface 1.1 m^2, vertex spacing 1-2 cm near the equator,
// like a 7,000-vertex body), touching side by side along x so that the contact is at the
// equator, not at the UV poles where rings crowd. Light contact: the source overlaps 2 cm and
// the target 1 cm (~5 % of each skin in reach of the partner's box); worst case: centres
// 0.2 m apart, every vertex in the box and a third of them 10-30 cm deep.
TEST(SkinMeter, SkinPairSpeed) {
  const double r = 0.3;
  const TriMesh a = UvSphere(Eigen::Vector3d::Zero(), r, 100, 71);
  const TriMesh b = UvSphere(Eigen::Vector3d(2 * r - 0.02, 0, 0), r, 100, 71);
  ASSERT_EQ(a.V.rows(), 7002);
  SkinMeter meter(a, b, a, b);

  PosedSkin skin(a);
  const Vertices moved = Translated(a.V, Eigen::Vector3d(0.001, 0, 0));
  double refit_cpu = 0, rebuild_cpu = 0;
  const double refit_ms = MeanMs(
      50,
      [&] {
        skin.Update(moved);
        skin.RefitTree();
      },
      &refit_cpu);
  TriMesh rebuilt = a;
  rebuilt.V = moved;
  const double rebuild_ms = MeanMs(
      20, [&] { TriangleTree fresh(rebuilt); }, &rebuild_cpu);
  std::printf(
      "[ metrics ] 7002-vertex skin tree per frame: refit %.3f ms (cpu %.3f), rebuild"
      " %.3f ms (cpu %.3f)\n",
      refit_ms, refit_cpu, rebuild_ms, rebuild_cpu);

  const Vertices target_b = Translated(b.V, Eigen::Vector3d(0.01, 0, 0));
  const Vertices close_b = Translated(b.V, Eigen::Vector3d(-(2 * r - 0.02) + 0.2, 0, 0));
  const Vertices apart_b = Translated(b.V, Eigen::Vector3d(0.5, 0, 0));
  for (int threads : {1, tbb::this_task_arena::max_concurrency()}) {
    tbb::task_arena arena(threads);
    double light = 0, worst = 0, apart = 0, light_cpu = 0, worst_cpu = 0, apart_cpu = 0;
    arena.execute([&] {
      light = MeanMs(
          30, [&] { meter.Measure(a.V, b.V, a.V, target_b); }, &light_cpu);
      worst = MeanMs(
          10, [&] { meter.Measure(a.V, close_b, a.V, close_b); }, &worst_cpu);
      apart = MeanMs(
          30, [&] { meter.Measure(a.V, apart_b, a.V, apart_b); }, &apart_cpu);
    });
    // The calling thread's CPU time is the whole cost only with one thread.
    std::printf(
        "[ metrics ] frame (penetration + contacts of 2 pairs of 7002-vertex skins,"
        " refits included), %d thread(s), wall ms (calling-thread cpu ms): light contact"
        " %.2f (%.2f), every vertex in box %.2f (%.2f), apart %.3f (%.3f)\n",
        threads, light, light_cpu, worst, worst_cpu, apart, apart_cpu);
  }
}

}  // namespace
}  // namespace aura::metrics
