#include "core/geometry/mesh_topology.h"

#include <gtest/gtest.h>

#include <numbers>

#include "tests/geometry/test_meshes.h"

namespace aura {
namespace {

using testing_meshes::CornerTetrahedron;
using testing_meshes::Cube;
using testing_meshes::Merge;
using testing_meshes::UvSphere;

TEST(MeshTopologyTest, CubeIsAClosedManifoldOfVolumeOne) {
  const TriMesh m = Cube();
  const MeshTopologyReport r = AnalyzeTopology(m);
  EXPECT_TRUE(r.closed_manifold()) << r.Describe();
  EXPECT_EQ(r.components, 1);
  EXPECT_EQ(r.euler_characteristic, 2);  // 8 - 18 + 12
  EXPECT_EQ(r.Describe(), "closed manifold, 1 component, chi=2");
  EXPECT_NEAR(EnclosedVolume(m), 1.0, 1e-15);
  EXPECT_NEAR(SurfaceArea(m), 6.0, 1e-15);
  EXPECT_TRUE(BoundaryLoops(m).empty());
}

TEST(MeshTopologyTest, VolumeIsTranslationInvariantFarFromTheOrigin) {
  const TriMesh m = Cube(2.0, Eigen::Vector3d(1e6, -3e6, 5e5));
  EXPECT_NEAR(EnclosedVolume(m), 8.0, 1e-9);
}

TEST(MeshTopologyTest, TetrahedronVolumeAndArea) {
  const TriMesh m = CornerTetrahedron();
  const MeshTopologyReport r = AnalyzeTopology(m);
  EXPECT_TRUE(r.closed_manifold()) << r.Describe();
  EXPECT_EQ(r.euler_characteristic, 2);
  EXPECT_NEAR(EnclosedVolume(m), 1.0 / 6.0, 1e-15);
  // Three right triangles of area 1/2 and an equilateral one of side sqrt(2).
  EXPECT_NEAR(SurfaceArea(m), 1.5 + std::sqrt(3.0) / 2.0, 1e-14);
}

TEST(MeshTopologyTest, AllFacesFlippedGivesNegativeVolume) {
  TriMesh m = Cube();
  m.F.col(1).swap(m.F.col(2));
  EXPECT_TRUE(AnalyzeTopology(m).closed_manifold());
  EXPECT_NEAR(EnclosedVolume(m), -1.0, 1e-15);
}

TEST(MeshTopologyTest, OpenBoxHasOneBoundaryLoopInFaceOrder) {
  TriMesh box = Cube();
  // Drop the two z = 1 faces (rows 2 and 3): the hole is the square 4-5-7-6.
  Triangles F(10, 3);
  F << box.F.topRows(2), box.F.bottomRows(8);
  box.F = F;
  const MeshTopologyReport r = AnalyzeTopology(box);
  EXPECT_FALSE(r.closed_manifold());
  EXPECT_EQ(r.boundary_edges, 4);
  EXPECT_EQ(r.nonmanifold_edges, 0);
  EXPECT_EQ(r.inconsistent_edges, 0);
  EXPECT_EQ(r.euler_characteristic, 1);  // a disk
  const auto loops = BoundaryLoops(box);
  ASSERT_EQ(loops.size(), 1u);
  ASSERT_EQ(loops[0].size(), 4u);
  // The side faces traverse the rim as 4 -> 6 -> 7 -> 5 (the removed top was 4-5-7-6, so the
  // rim runs opposite to it): a cap in reversed loop order restores the top.
  std::vector<int> loop = loops[0];
  std::rotate(loop.begin(), std::find(loop.begin(), loop.end(), 4), loop.end());
  EXPECT_EQ(loop, (std::vector<int>{4, 6, 7, 5}));
}

TEST(MeshTopologyTest, OneFlippedFaceGivesThreeInconsistentEdges) {
  TriMesh m = Cube();
  std::swap(m.F(2, 1), m.F(2, 2));  // a z = 1 triangle: its cone from the origin is 1/6
  const MeshTopologyReport r = AnalyzeTopology(m);
  EXPECT_FALSE(r.closed_manifold());
  EXPECT_EQ(r.inconsistent_edges, 3) << r.Describe();
  EXPECT_EQ(r.boundary_edges, 0);
  EXPECT_EQ(r.nonmanifold_edges, 0);
  EXPECT_NEAR(EnclosedVolume(m), 1.0 - 2.0 / 6.0, 1e-15);
}

TEST(MeshTopologyTest, ThreeTrianglesOnOneEdgeAreNonManifold) {
  TriMesh m;
  m.V.resize(5, 3);
  m.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1;
  m.F.resize(3, 3);
  m.F << 0, 1, 2, 1, 0, 3, 0, 1, 4;  // edge 0-1 used three times
  const MeshTopologyReport r = AnalyzeTopology(m);
  EXPECT_EQ(r.nonmanifold_edges, 1) << r.Describe();
  EXPECT_EQ(r.boundary_edges, 6);
  EXPECT_FALSE(r.closed_manifold());
}

TEST(MeshTopologyTest, TwoTrianglesOnTheSameThreeVerticesFormAClosedPillow) {
  // Two faces sharing all three edges, oppositely oriented: closed, chi = 3 - 3 + 2 = 2, and
  // zero volume.
  TriMesh m;
  m.V.resize(3, 3);
  m.V << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  m.F.resize(2, 3);
  m.F << 0, 1, 2, 0, 2, 1;
  const MeshTopologyReport r = AnalyzeTopology(m);
  EXPECT_TRUE(r.closed_manifold()) << r.Describe();
  EXPECT_EQ(r.euler_characteristic, 2);
  EXPECT_NEAR(EnclosedVolume(m), 0.0, 1e-15);
  // The same orientation twice: every edge inconsistent.
  m.F.row(1) << 0, 1, 2;
  EXPECT_EQ(AnalyzeTopology(m).inconsistent_edges, 3);
}

TEST(MeshTopologyTest, TwoTetrahedraTouchingAtAVertexAreNotAManifold) {
  TriMesh b = CornerTetrahedron();
  b.V = (-b.V).eval();  // point reflection: vertex 0 stays at the origin, faces turn inward
  b.F.col(1).swap(b.F.col(2));
  TriMesh m = Merge(CornerTetrahedron(), b);
  m.F = (m.F.array() == 4).select(0, m.F);  // weld b's origin vertex onto a's
  const MeshTopologyReport r = AnalyzeTopology(m);
  EXPECT_EQ(r.boundary_edges, 0);
  EXPECT_EQ(r.nonmanifold_edges, 0);
  EXPECT_EQ(r.inconsistent_edges, 0);
  EXPECT_EQ(r.nonmanifold_vertices, 1) << r.Describe();
  EXPECT_EQ(r.components, 1);
  EXPECT_FALSE(r.closed_manifold());
  EXPECT_NEAR(EnclosedVolume(m), 2.0 / 6.0, 1e-15);
}

TEST(MeshTopologyTest, DisjointPiecesAreCountedAndUnusedVerticesIgnored) {
  TriMesh m = Merge(Cube(), Cube(1.0, Eigen::Vector3d(3, 0, 0)));
  m.V.conservativeResize(m.V.rows() + 1, 3);  // an unreferenced vertex
  m.V.row(m.V.rows() - 1) << 9, 9, 9;
  const MeshTopologyReport r = AnalyzeTopology(m);
  EXPECT_TRUE(r.closed_manifold()) << r.Describe();
  EXPECT_EQ(r.components, 2);
  EXPECT_EQ(r.euler_characteristic, 4);
  EXPECT_NEAR(EnclosedVolume(m), 2.0, 1e-14);
}

TEST(MeshTopologyTest, UvSphereVolumeApproachesTheBall) {
  const TriMesh m = UvSphere(Eigen::Vector3d(0.3, 0, 0), 0.5, 64, 32);
  EXPECT_TRUE(AnalyzeTopology(m).closed_manifold());
  const double exact = 4.0 / 3.0 * std::numbers::pi * 0.125;
  EXPECT_LT(EnclosedVolume(m), exact);  // inscribed polyhedron
  EXPECT_GT(EnclosedVolume(m), 0.99 * exact);
}

}  // namespace
}  // namespace aura
