#include "core/geometry/iso_surface.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>
#include <tbb/global_control.h>
#include <unordered_map>
#include <array>
#include <cstdint>
#include <cstring>
#include <algorithm>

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


// The original single-sweep extractor (cells by k, j, i; vertices numbered by first use,
// welded with a hash map): the reference the parallel, block-skipping one must reproduce
// bit for bit, in vertex and triangle order.
TriMesh ReferenceExtract(const ScalarGrid& grid, double iso) {
  if (grid.dims.minCoeff() < 2) return {};
  const int perms[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};
  std::array<std::array<int, 4>, 6> tets{};
  for (int t = 0; t < 6; ++t) {
    const int c1 = 1 << perms[t][0], c2 = c1 | (1 << perms[t][1]);
    tets[t] = {0, c1, c2, 7};
    if (t >= 3) std::swap(tets[t][2], tets[t][3]);
  }
  std::unordered_map<std::uint64_t, int> vertex_of_edge;
  std::vector<Eigen::Vector3d> positions;
  std::vector<std::array<int, 3>> faces;
  auto edge_vertex = [&](const Eigen::Vector3i& a, const Eigen::Vector3i& b) {
    const Eigen::Vector3i& lo = (a.array() <= b.array()).all() ? a : b;
    const Eigen::Vector3i& hi = (&lo == &a) ? b : a;
    const Eigen::Vector3i d = hi - lo;
    const std::uint64_t key = static_cast<std::uint64_t>(grid.Index(lo.x(), lo.y(), lo.z())) * 8u +
                              static_cast<std::uint64_t>(d.x() | (d.y() << 1) | (d.z() << 2));
    const auto [it, inserted] = vertex_of_edge.try_emplace(key, static_cast<int>(positions.size()));
    if (inserted) {
      const double va = grid.At(lo.x(), lo.y(), lo.z()), vb = grid.At(hi.x(), hi.y(), hi.z());
      const double t = std::clamp((iso - va) / (vb - va), 1e-6, 1.0 - 1e-6);
      const Eigen::Vector3d pa = grid.Point(lo.x(), lo.y(), lo.z());
      const Eigen::Vector3d pb = grid.Point(hi.x(), hi.y(), hi.z());
      positions.push_back(pa + t * (pb - pa));
    }
    return it->second;
  };
  const Eigen::Vector3i& n = grid.dims;
  for (int k = 0; k + 1 < n.z(); ++k)
    for (int j = 0; j + 1 < n.y(); ++j)
      for (int i = 0; i + 1 < n.x(); ++i) {
        Eigen::Vector3i corner[8];
        bool inside[8];
        for (int c = 0; c < 8; ++c) {
          corner[c] = Eigen::Vector3i(i, j, k) + Eigen::Vector3i(c & 1, (c >> 1) & 1, (c >> 2) & 1);
          inside[c] = grid.At(corner[c].x(), corner[c].y(), corner[c].z()) < iso;
        }
        for (const auto& tet : tets) {
          std::array<Eigen::Vector3i, 4> p;
          std::array<bool, 4> in;
          int num_inside = 0;
          for (int v = 0; v < 4; ++v) p[v] = corner[tet[v]], num_inside += in[v] = inside[tet[v]];
          if (num_inside == 0 || num_inside == 4) continue;
          if (num_inside == 1 || num_inside == 3) {
            static constexpr int kLoneFirst[4][4] = {{0, 1, 2, 3}, {1, 0, 3, 2}, {2, 3, 0, 1}, {3, 2, 1, 0}};
            int s = 0;
            while (in[s] != (num_inside == 1)) ++s;
            const int* q = kLoneFirst[s];
            const int e1 = edge_vertex(p[q[0]], p[q[1]]);
            const int e2 = edge_vertex(p[q[0]], p[q[2]]);
            const int e3 = edge_vertex(p[q[0]], p[q[3]]);
            faces.push_back(num_inside == 1 ? std::array<int, 3>{e1, e2, e3} : std::array<int, 3>{e1, e3, e2});
            continue;
          }
          static constexpr int kPairFirst[6][4] = {{0, 1, 2, 3}, {0, 2, 3, 1}, {0, 3, 1, 2},
                                                   {1, 2, 0, 3}, {1, 3, 2, 0}, {2, 3, 0, 1}};
          for (const auto& q : kPairFirst) {
            if (!in[q[0]] || !in[q[1]]) continue;
            const int ac = edge_vertex(p[q[0]], p[q[2]]);
            const int ad = edge_vertex(p[q[0]], p[q[3]]);
            const int bd = edge_vertex(p[q[1]], p[q[3]]);
            const int bc = edge_vertex(p[q[1]], p[q[2]]);
            faces.push_back({ac, ad, bd});
            faces.push_back({ac, bd, bc});
            break;
          }
        }
      }
  TriMesh mesh;
  mesh.V.resize(static_cast<Eigen::Index>(positions.size()), 3);
  for (std::size_t v = 0; v < positions.size(); ++v) mesh.V.row(static_cast<Eigen::Index>(v)) = positions[v].transpose();
  mesh.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t f = 0; f < faces.size(); ++f)
    mesh.F.row(static_cast<Eigen::Index>(f)) << faces[f][0], faces[f][1], faces[f][2];
  return mesh;
}

bool BitIdentical(const TriMesh& a, const TriMesh& b) {
  return a.V.rows() == b.V.rows() && a.F.rows() == b.F.rows() &&
         (a.V.size() == 0 || std::memcmp(a.V.data(), b.V.data(), sizeof(double) * a.V.size()) == 0) &&
         a.F == b.F;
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

TEST(IsoSurfaceTest, MatchesTheSingleSweepReferenceBitForBit) {
  // Smooth fields of several shapes and sizes (odd dims, grids thinner than a slab or a run,
  // a surface crossing slab and run borders) and white noise, which exercises every
  // tetrahedron case and a non-manifold-looking soup of tiny components.
  std::vector<ScalarGrid> grids;
  grids.push_back(SphereGrid(1.0, 0.05));
  grids.push_back(SphereGrid(0.3, 0.1, {0.05, 0.0, -0.02}));
  {
    ScalarGrid g = MakeGrid({-1, -1, -0.5}, {1, 1, 0.5}, 0.04);  // torus
    FillGrid(&g, [](const Eigen::Vector3d& p) { return std::hypot(std::hypot(p.x(), p.y()) - 0.6, p.z()) - 0.25; });
    grids.push_back(g);
  }
  for (const Eigen::Vector3i& dims : {Eigen::Vector3i(37, 23, 19), Eigen::Vector3i(2, 2, 2), Eigen::Vector3i(40, 3, 9),
                                     Eigen::Vector3i(3, 17, 2)}) {
    ScalarGrid g;
    g.origin = {0.1, -0.2, 0.3};
    g.spacing = 0.01;
    g.dims = dims;
    std::mt19937 rng(static_cast<unsigned>(dims.prod()));
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    g.values.resize(g.NumSamples());
    for (double& v : g.values) v = u(rng);
    grids.push_back(g);
  }
  for (std::size_t i = 0; i < grids.size(); ++i) {
    const TriMesh expected = ReferenceExtract(grids[i], 0.0);
    const TriMesh actual = ExtractIsoSurface(grids[i], 0.0);
    EXPECT_TRUE(BitIdentical(actual, expected)) << "grid " << i << ": " << actual.V.rows() << " vs "
                                                << expected.V.rows() << " vertices";
    EXPECT_TRUE(BitIdentical(ExtractIsoSurface(grids[i], 0.2), ReferenceExtract(grids[i], 0.2))) << "grid " << i;
  }
}

TEST(IsoSurfaceTest, OutputDoesNotDependOnTheThreadCount) {
  const ScalarGrid g = SphereGrid(1.0, 0.04);
  const TriMesh serial = [&] {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    return ExtractIsoSurface(g, 0.0);
  }();
  for (int run = 0; run < 3; ++run) EXPECT_TRUE(BitIdentical(ExtractIsoSurface(g, 0.0), serial)) << run;
  tbb::global_control many(tbb::global_control::max_allowed_parallelism, 8);
  EXPECT_TRUE(BitIdentical(ExtractIsoSurface(g, 0.0), serial));
}

}  // namespace
}  // namespace aura
