#include "core/geometry/signed_distance_grid.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <numbers>

#include "core/geometry/iso_surface.h"
#include "core/geometry/mesh_topology.h"
#include "tests/geometry/test_meshes.h"

namespace aura {
namespace {

using testing_meshes::Cube;
using testing_meshes::UvSphere;

double Seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

TEST(SignedDistanceGridTest, CubeGridLayoutAndValues) {
  const ScalarGrid g = ComputeSignedDistanceGrid(Cube(), 0.25, 0.5);
  EXPECT_TRUE(g.origin.isApprox(Eigen::Vector3d::Constant(-0.5)));
  EXPECT_EQ(g.dims, Eigen::Vector3i(9, 9, 9));  // [-0.5, 1.5] at 0.25
  EXPECT_NEAR(g.At(4, 4, 4), -0.5, 1e-15);      // (0.5, 0.5, 0.5), the centre
  EXPECT_NEAR(g.At(0, 4, 4), 0.5, 1e-15);       // (-0.5, 0.5, 0.5)
  EXPECT_NEAR(g.At(0, 0, 0), std::sqrt(0.75), 1e-15);
  EXPECT_EQ(g.At(2, 4, 4), 0.0);                // (0, 0.5, 0.5) on the surface
}

TEST(SignedDistanceGridTest, SphereSamplesWithinSagOfTheAnalyticDistance) {
  const Eigen::Vector3d c(0.02, -0.01, 0.03);
  const int stacks = 24;
  const ScalarGrid g = ComputeSignedDistanceGrid(UvSphere(c, 0.5, 48, stacks), 0.05, 0.2);
  // The inscribed polyhedron is within its sag of the sphere, so its distance is too.
  const double sag = 0.5 * (1.0 - std::cos(std::numbers::pi / stacks));
  for (int k = 0; k < g.dims.z(); ++k)
    for (int j = 0; j < g.dims.y(); ++j)
      for (int i = 0; i < g.dims.x(); ++i)
        ASSERT_NEAR(g.At(i, j, k), (g.Point(i, j, k) - c).norm() - 0.5, sag + 1e-12);
}

TEST(SignedDistanceGridTest, NarrowBandKeepsBandExactAndBoundsTheRest) {
  const TriMesh m = UvSphere(Eigen::Vector3d::Zero(), 0.5, 48, 24);
  const double h = 0.04, band = 0.1;
  const ScalarGrid exact = ComputeSignedDistanceGrid(m, h, 0.4);
  const ScalarGrid banded = ComputeSignedDistanceGrid(m, h, 0.4, band);
  ASSERT_EQ(exact.dims, banded.dims);
  int bounded = 0;
  for (std::size_t s = 0; s < exact.values.size(); ++s) {
    const double e = exact.values[s], b = banded.values[s];
    if (std::abs(e) <= band) {
      ASSERT_EQ(b, e) << s;
    } else {
      ASSERT_EQ(std::signbit(b), std::signbit(e)) << s;
      ASSERT_LE(std::abs(b), std::abs(e) + 1e-12) << s;
      ASSERT_GE(std::abs(b), std::abs(e) - 3.0 * std::sqrt(3.0) * h - 1e-12) << s;
      ASSERT_GT(std::abs(b), band) << s;
      bounded += b != e;
    }
  }
  EXPECT_GT(bounded, static_cast<int>(exact.values.size() / 4));  // the band did skip work
  // Iso-surfaces inside the band are identical.
  const TriMesh a = ExtractIsoSurface(exact, 0.05), b = ExtractIsoSurface(banded, 0.05);
  EXPECT_EQ(a.V, b.V);
  EXPECT_EQ(a.F, b.F);
}

TEST(SignedDistanceGridTest, OffsetSurfaceOfASphereIsTheLargerSphere) {
  const ScalarGrid g = ComputeSignedDistanceGrid(UvSphere(Eigen::Vector3d::Zero(), 0.5, 64, 32), 0.03, 0.25);
  const TriMesh offset = ExtractIsoSurface(g, 0.15);
  EXPECT_TRUE(AnalyzeTopology(offset).closed_manifold());
  const double exact = 4.0 / 3.0 * std::numbers::pi * std::pow(0.65, 3);
  EXPECT_NEAR(EnclosedVolume(offset), exact, 0.02 * exact);
}

// The size the aura pipeline runs at: a 7,082-vertex / 14,160-face mesh, 2 cm spacing, 20 cm
// padding, ~2.2 million samples, with the narrow band the offset surface needs. (A sphere is
// the worst case for exact far samples: its centre is equidistant from every face, which is
// why exact values everywhere take many times longer here; see the header.)
// The time is printed, not asserted (speed belongs to the benchmarks; a sanitizer build runs
// several times slower).
TEST(SignedDistanceGridTest, BodySizedNarrowBandGrid) {
  const TriMesh m = UvSphere(Eigen::Vector3d::Zero(), 1.1, 120, 60);
  ASSERT_EQ(m.F.rows(), 14160);
  const auto start = std::chrono::steady_clock::now();
  const ScalarGrid g = ComputeSignedDistanceGrid(m, 0.02, 0.2, 0.1);
  const double seconds = Seconds(start);
  std::printf("ComputeSignedDistanceGrid: %zu samples, narrow band 0.1 m, %.2f s\n",
              g.NumSamples(), seconds);
  EXPECT_GT(g.NumSamples(), 2000000u);
  // Spot checks against the analytic sphere (sag of 60 stacks: 1.5 mm).
  EXPECT_NEAR(g.Sample(Eigen::Vector3d(1.2, 0, 0)), 0.1, 2e-3);
  EXPECT_NEAR(g.Sample(Eigen::Vector3d(0, 1.05, 0)), -0.05, 2e-3);
  EXPECT_LT(g.Sample(Eigen::Vector3d::Zero()), -0.1);
  EXPECT_GT(g.values[0], 0.1);
}

}  // namespace
}  // namespace aura
