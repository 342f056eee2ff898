#include "core/geometry/iso_surface.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "core/geometry/mesh_topology.h"
#include "core/geometry/scalar_grid.h"

namespace aura {
namespace {

// Off the grid's lattice so that no symmetry hides an orientation or welding bug.
const Eigen::Vector3d kCenter(0.013, -0.021, 0.007);

ScalarGrid SphereGrid(double radius, double spacing, const Eigen::Vector3d& center = kCenter) {
  const Eigen::Vector3d pad = Eigen::Vector3d::Constant(radius + 3 * spacing);
  ScalarGrid g = MakeGrid(center - pad, center + pad, spacing);
  FillGrid(&g, [&](const Eigen::Vector3d& p) { return (p - center).norm() - radius; });
  return g;
}

double MinTriangleArea(const TriMesh& m) {
  double min_area = INFINITY;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
    min_area = std::min(min_area, 0.5 * (b - a).cross(c - a).norm());
  }
  return min_area;
}

class SphereAtResolution : public testing::TestWithParam<double> {};

TEST_P(SphereAtResolution, ClosedManifoldOutwardAndOnTheSphere) {
  const double r = 1.0, h = GetParam();
  const TriMesh m = ExtractIsoSurface(SphereGrid(r, h), 0.0);
  ASSERT_GT(m.F.rows(), 0);
  const MeshTopologyReport topo = AnalyzeTopology(m);
  EXPECT_TRUE(topo.closed_manifold()) << topo.Describe();
  EXPECT_EQ(topo.components, 1) << topo.Describe();
  EXPECT_EQ(topo.euler_characteristic, 2) << topo.Describe();

  // Each vertex is the zero of the linear interpolant of f = |x - c| - r along a tetrahedron
  // edge of length L <= sqrt(3) h. f is convex, so the true f there lies in
  // [-(L^2 / 8) max f'', 0], with f'' <= 1 / |x - c| <= 1 / (r - L) along the edge; the 1e-6
  // L term is the clamp that keeps vertices off the samples.
  const double L = std::sqrt(3.0) * h;
  const double below = L * L / (8.0 * (r - L)) + 1e-6 * L;
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) {
    const double f = (m.V.row(v).transpose() - kCenter).norm() - r;
    EXPECT_LE(f, 1e-6 * L) << "vertex " << v;
    EXPECT_GE(f, -below) << "vertex " << v;
  }
  // Faces counter-clockwise from outside give positive enclosed volume.
  const double exact = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  EXPECT_NEAR(EnclosedVolume(m), exact, 0.02 * exact);
  EXPECT_NEAR(SurfaceArea(m), 4.0 * std::numbers::pi * r * r, 0.03 * 4.0 * std::numbers::pi);
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {  // each normal points away from the centre
    const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
    ASSERT_GT((b - a).cross(c - a).dot((a + b + c) / 3.0 - kCenter), 0.0) << "face " << f;
  }
}

INSTANTIATE_TEST_SUITE_P(Spacings, SphereAtResolution, testing::Values(0.15, 0.1, 0.05, 0.031));

TEST(IsoSurfaceTest, IsoValueSelectsTheOffsetSurface) {
  // {|x - c| - 1 == 0.3} is the sphere of radius 1.3; the box pads beyond it.
  const double exact = 4.0 / 3.0 * std::numbers::pi * std::pow(1.3, 3);
  const Eigen::Vector3d pad = Eigen::Vector3d::Constant(1.5);
  ScalarGrid g = MakeGrid(kCenter - pad, kCenter + pad, 0.05);
  FillGrid(&g, [](const Eigen::Vector3d& p) { return (p - kCenter).norm() - 1.0; });
  const TriMesh offset = ExtractIsoSurface(g, 0.3);
  EXPECT_TRUE(AnalyzeTopology(offset).closed_manifold());
  EXPECT_NEAR(EnclosedVolume(offset), exact, 0.01 * exact);
}

TEST(IsoSurfaceTest, SamplesExactlyAtIsoGiveNoDegenerateTriangles) {
  // Centre on a sample and radius 8 spacings: the six axis samples are exactly at iso, and
  // with f = |x|^2 - r^2 (exact in binary for these integers) many more are.
  const double h = 0.125, r = 1.0;
  const Eigen::Vector3d pad = Eigen::Vector3d::Constant(r + 4 * h);
  ScalarGrid g = MakeGrid(-pad, pad, h);
  FillGrid(&g, [&](const Eigen::Vector3d& p) { return p.squaredNorm() - r * r; });
  int exact_hits = 0;
  for (double v : g.values) exact_hits += v == 0.0;
  ASSERT_GE(exact_hits, 6);
  const TriMesh m = ExtractIsoSurface(g, 0.0);
  const MeshTopologyReport topo = AnalyzeTopology(m);
  EXPECT_TRUE(topo.closed_manifold()) << topo.Describe();
  EXPECT_EQ(topo.euler_characteristic, 2);
  EXPECT_GT(MinTriangleArea(m), 0.0);
  EXPECT_GT(EnclosedVolume(m), 0.0);
}

TEST(IsoSurfaceTest, TwoDisjointSpheresGiveTwoComponents) {
  const Eigen::Vector3d c1(-0.7, 0.01, 0.02), c2(0.72, -0.03, 0.0);
  ScalarGrid g = MakeGrid({-1.4, -0.8, -0.8}, {1.4, 0.8, 0.8}, 0.05);
  FillGrid(&g, [&](const Eigen::Vector3d& p) {
    return std::min((p - c1).norm() - 0.5, (p - c2).norm() - 0.5);
  });
  const TriMesh m = ExtractIsoSurface(g, 0.0);
  const MeshTopologyReport topo = AnalyzeTopology(m);
  EXPECT_TRUE(topo.closed_manifold()) << topo.Describe();
  EXPECT_EQ(topo.components, 2) << topo.Describe();
  EXPECT_EQ(topo.euler_characteristic, 4) << topo.Describe();
  const double exact = 2 * 4.0 / 3.0 * std::numbers::pi * 0.125;
  EXPECT_NEAR(EnclosedVolume(m), exact, 0.02 * exact);
}

TEST(IsoSurfaceTest, TorusHasEulerCharacteristicZero) {
  const double R = 0.6, r = 0.25;
  ScalarGrid g = MakeGrid({-1, -1, -0.5}, {1, 1, 0.5}, 0.04);
  FillGrid(&g, [&](const Eigen::Vector3d& p) {
    const double q = std::hypot(p.x(), p.y()) - R;
    return std::hypot(q, p.z()) - r;
  });
  const TriMesh m = ExtractIsoSurface(g, 0.0);
  const MeshTopologyReport topo = AnalyzeTopology(m);
  EXPECT_TRUE(topo.closed_manifold()) << topo.Describe();
  EXPECT_EQ(topo.components, 1);
  EXPECT_EQ(topo.euler_characteristic, 0) << topo.Describe();
  const double exact = 2.0 * std::numbers::pi * std::numbers::pi * R * r * r;
  EXPECT_NEAR(EnclosedVolume(m), exact, 0.02 * exact);
}

TEST(IsoSurfaceTest, SurfaceMeetingTheBorderIsOpenThere) {
  // The plane z = 0.5 inside the unit box: a single square patch with one boundary loop.
  ScalarGrid g = MakeGrid({0, 0, 0}, {1, 1, 1}, 0.1);
  FillGrid(&g, [](const Eigen::Vector3d& p) { return p.z() - 0.5 + 0.01; });
  const TriMesh m = ExtractIsoSurface(g, 0.0);
  const MeshTopologyReport topo = AnalyzeTopology(m);
  EXPECT_GT(topo.boundary_edges, 0);
  EXPECT_EQ(topo.euler_characteristic, 1);
  EXPECT_EQ(BoundaryLoops(m).size(), 1u);
  EXPECT_NEAR(SurfaceArea(m), 1.0, 1e-9);
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) EXPECT_NEAR(m.V(v, 2), 0.49, 1e-9);
  // Normal toward larger values: +z.
  const Eigen::Vector3d a = m.V.row(m.F(0, 0)), b = m.V.row(m.F(0, 1)), c = m.V.row(m.F(0, 2));
  EXPECT_GT((b - a).cross(c - a).z(), 0.0);
}

TEST(IsoSurfaceTest, NoCrossingGivesEmptyMesh) {
  ScalarGrid g = MakeGrid({0, 0, 0}, {1, 1, 1}, 0.25);
  FillGrid(&g, [](const Eigen::Vector3d&) { return 1.0; });
  const TriMesh m = ExtractIsoSurface(g, 0.0);
  EXPECT_EQ(m.F.rows(), 0);
  EXPECT_EQ(m.V.rows(), 0);
}

}  // namespace
}  // namespace aura
