#include "core/geometry/scalar_grid.h"

#include <gtest/gtest.h>

#include <atomic>

namespace aura {
namespace {

// An affine field is reproduced exactly by trilinear interpolation, and its gradient is the
// constant coefficient vector: a known answer for Sample and Gradient everywhere in the box.
double Affine(const Eigen::Vector3d& p) { return 0.5 + 2.0 * p.x() - 3.0 * p.y() + 0.25 * p.z(); }

TEST(ScalarGridTest, MakeGridCoversTheBox) {
  const ScalarGrid g = MakeGrid({-1, 0, 2}, {1, 0.5, 2.05}, 0.1);
  EXPECT_EQ(g.dims, Eigen::Vector3i(21, 6, 2));
  EXPECT_EQ(g.values.size(), 21u * 6u * 2u);
  EXPECT_TRUE(g.Point(0, 0, 0).isApprox(Eigen::Vector3d(-1, 0, 2)));
  EXPECT_TRUE((g.MaxCorner().array() >= Eigen::Array3d(1, 0.5, 2.05) - 1e-12).all());
}

TEST(ScalarGridTest, IndexIsXFastestThenYThenZ) {
  ScalarGrid g = MakeGrid({0, 0, 0}, {0.3, 0.2, 0.1}, 0.1);  // 4 x 3 x 2
  EXPECT_EQ(g.Index(0, 0, 0), 0u);
  EXPECT_EQ(g.Index(1, 0, 0), 1u);
  EXPECT_EQ(g.Index(0, 1, 0), 4u);
  EXPECT_EQ(g.Index(0, 0, 1), 12u);
  EXPECT_EQ(g.Index(3, 2, 1), 23u);
}

TEST(ScalarGridTest, FillGridEvaluatesEverySampleOnce) {
  ScalarGrid g = MakeGrid({0, 0, 0}, {1, 1, 1}, 0.05);
  std::atomic<int> calls{0};
  FillGrid(&g, [&](const Eigen::Vector3d& p) {
    ++calls;
    return Affine(p);
  });
  EXPECT_EQ(static_cast<std::size_t>(calls.load()), g.NumSamples());
  for (int k = 0; k < g.dims.z(); k += 3)
    for (int j = 0; j < g.dims.y(); j += 5)
      for (int i = 0; i < g.dims.x(); i += 7)
        EXPECT_DOUBLE_EQ(g.At(i, j, k), Affine(g.Point(i, j, k)));
}

TEST(ScalarGridTest, TrilinearReproducesAffineFieldsAndTheirGradient) {
  ScalarGrid g = MakeGrid({-1, -1, -1}, {1, 1, 1}, 0.25);
  FillGrid(&g, Affine);
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.1, -0.37, 0.9), Eigen::Vector3d(-1, 1, 0),
                                  Eigen::Vector3d(0.999, 0.5, -0.126)}) {
    EXPECT_NEAR(g.Sample(p), Affine(p), 1e-12);
    EXPECT_TRUE(g.Gradient(p).isApprox(Eigen::Vector3d(2, -3, 0.25), 1e-12));
  }
}

TEST(ScalarGridTest, SampleInterpolatesBilinearTermAndClampsOutside) {
  // f = x*y*z is trilinear, so the interpolant equals it inside the box; outside, values are
  // those at the clamped point.
  ScalarGrid g = MakeGrid({0, 0, 0}, {1, 1, 1}, 0.5);
  FillGrid(&g, [](const Eigen::Vector3d& p) { return p.x() * p.y() * p.z(); });
  EXPECT_NEAR(g.Sample({0.3, 0.6, 0.9}), 0.3 * 0.6 * 0.9, 1e-12);
  EXPECT_TRUE(g.Gradient({0.3, 0.6, 0.9}).isApprox(Eigen::Vector3d(0.54, 0.27, 0.18), 1e-12));
  EXPECT_NEAR(g.Sample({5, 0.5, -3}), g.Sample({1, 0.5, 0}), 1e-15);
  EXPECT_NEAR(g.Sample({5, 5, 5}), 1.0, 1e-15);
}

}  // namespace
}  // namespace aura
