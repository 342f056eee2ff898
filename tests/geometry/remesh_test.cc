#include "core/geometry/remesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/geometry/iso_surface.h"
#include "core/geometry/mesh_topology.h"
#include "core/geometry/scalar_grid.h"
#include "core/geometry/self_intersection.h"
#include "tests/geometry/test_meshes.h"

namespace aura {
namespace {

constexpr double kRadius = 1.0;

Eigen::Vector3d OntoSphere(const Eigen::Vector3d& p) { return kRadius * p.normalized(); }

// A deliberately bad input: a lat-long sphere with slivers and two valence-48 poles.
TriMesh BadSphere() { return testing_meshes::UvSphere(Eigen::Vector3d::Zero(), kRadius, 48, 24); }

double ExpectedVertices(double area, double edge) { return area / (std::sqrt(3.0) / 2 * edge * edge); }

TEST(Remesh, UniformSphereStaysClosedOnSurfaceAndImproves) {
  const TriMesh input = BadSphere();
  RemeshOptions opt;
  const double edge = 0.15;
  opt.target_edge_length = [&](const Eigen::Vector3d&) { return edge; };
  opt.project = OntoSphere;
  const TriMesh out = Remesh(input, opt);

  const MeshTopologyReport topo = AnalyzeTopology(out);
  EXPECT_TRUE(topo.closed_manifold()) << topo.Describe();
  EXPECT_EQ(topo.components, 1);
  EXPECT_EQ(topo.euler_characteristic, 2);
  EXPECT_GT(EnclosedVolume(out), 0);  // orientation kept outward

  const double expected = ExpectedVertices(4 * std::numbers::pi * kRadius * kRadius, edge);
  EXPECT_NEAR(out.V.rows(), expected, 0.15 * expected) << "expected about " << expected;
  for (int v = 0; v < out.V.rows(); ++v) EXPECT_NEAR(out.V.row(v).norm(), kRadius, 1e-9);

  EXPECT_TRUE(FindSelfIntersections(out, 10).empty());
  // The lat-long input has ~7.4 degree pole slivers; a Botsch-Kobbelt result has none below
  // ~25 degrees on a smooth closed surface.
  EXPECT_LT(MinimumAngle(input), 0.15);
  EXPECT_GT(MinimumAngle(out), 25.0 * std::numbers::pi / 180);
}

TEST(Remesh, FollowsSizingFieldAndDecimatesIsoSurface) {
  // A fine marching-tetrahedra sphere (many tiny, badly shaped triangles), remeshed with edges
  // growing from 0.06 at the south pole to 0.24 at the north pole.
  ScalarGrid grid = MakeGrid(Eigen::Vector3d::Constant(-1.3), Eigen::Vector3d::Constant(1.3), 0.04);
  FillGrid(&grid, [](const Eigen::Vector3d& p) { return p.norm() - kRadius; });
  const TriMesh input = ExtractIsoSurface(grid, 0.0);
  ASSERT_TRUE(AnalyzeTopology(input).closed_manifold());

  RemeshOptions opt;
  auto size = [](const Eigen::Vector3d& p) { return 0.06 + 0.09 * (p.normalized().z() + 1); };
  opt.target_edge_length = size;
  opt.project = OntoSphere;
  const TriMesh out = Remesh(input, opt);
  EXPECT_LT(out.V.rows(), input.V.rows() / 4);

  const MeshTopologyReport topo = AnalyzeTopology(out);
  EXPECT_TRUE(topo.closed_manifold()) << topo.Describe();
  EXPECT_EQ(topo.euler_characteristic, 2);
  EXPECT_TRUE(FindSelfIntersections(out, 10).empty());

  // Mean edge length relative to the local target stays within the 4/5 .. 4/3 band.
  double ratio_sum = 0;
  int n = 0;
  double south = 0, north = 0;
  int ns = 0, nn = 0;
  for (int f = 0; f < out.F.rows(); ++f) {
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d a = out.V.row(out.F(f, i)), b = out.V.row(out.F(f, (i + 1) % 3));
      const double len = (a - b).norm();
      ratio_sum += len / size(0.5 * (a + b));
      ++n;
      const double z = (0.5 * (a + b)).normalized().z();
      if (z < -0.8) south += len, ++ns;
      if (z > 0.8) north += len, ++nn;
    }
  }
  EXPECT_NEAR(ratio_sum / n, 1.0, 0.2);
  ASSERT_GT(ns, 0);
  ASSERT_GT(nn, 0);
  EXPECT_GT(north / nn, 2.0 * south / ns);  // targets differ by ~3.3x between the caps
  EXPECT_GT(MinimumAngle(out), 15.0 * std::numbers::pi / 180);
}

}  // namespace
}  // namespace aura
