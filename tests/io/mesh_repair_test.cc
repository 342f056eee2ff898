#include "core/io/mesh_repair.h"

#include <gtest/gtest.h>

#include "core/geometry/mesh_topology.h"
#include "core/skeleton/joints.h"

namespace aura {
namespace {

// The box [0,2] x [0,1] x [0,3] with one quad of four split vertices per face, as a glTF
// exporter writes it; `open` leaves out the top (y = 1) face.
TriMesh SplitBox(bool open) {
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {0, 4, 6, 2}, {1, 3, 7, 5}, {2, 6, 7, 3}};
  const int faces = open ? 5 : 6;
  TriMesh m;
  m.V.resize(4 * faces, 3);
  m.F.resize(2 * faces, 3);
  for (int q = 0; q < faces; ++q) {
    for (int k = 0; k < 4; ++k) {
      const int c = quads[q][k];
      m.V.row(4 * q + k) << 2.0 * (c & 1), (c >> 1) & 1, 3.0 * ((c >> 2) & 1);
    }
    m.F.row(2 * q) << 4 * q, 4 * q + 1, 4 * q + 2;
    m.F.row(2 * q + 1) << 4 * q, 4 * q + 2, 4 * q + 3;
  }
  return m;
}

TEST(WeldVertices, MergesSplitCornersAndKeepsTheMap) {
  const TriMesh box = SplitBox(false);
  const WeldResult weld = WeldVertices(box);
  EXPECT_EQ(weld.mesh.V.rows(), 8);
  EXPECT_EQ(weld.vertices_merged, 16);
  EXPECT_EQ(weld.vertices_unused, 0);
  ASSERT_EQ(weld.welded_of_original.size(), 24u);
  for (int v = 0; v < 24; ++v) {
    EXPECT_EQ(weld.mesh.V.row(weld.welded_of_original[v]), box.V.row(v));
  }
  EXPECT_TRUE(AnalyzeTopology(weld.mesh).closed_manifold());
  EXPECT_NEAR(EnclosedVolume(weld.mesh), 6.0, 1e-12);
}

TEST(WeldVertices, DropsDegenerateTrianglesAndUnusedVertices) {
  TriMesh m;
  m.V.resize(5, 3);
  m.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 0, 0, 9, 9, 9;  // 3 duplicates 1; 4 is unused
  m.F.resize(2, 3);
  m.F << 0, 1, 2, 0, 1, 3;
  const WeldResult weld = WeldVertices(m);
  EXPECT_EQ(weld.mesh.V.rows(), 3);
  EXPECT_EQ(weld.mesh.F.rows(), 1);
  EXPECT_EQ(weld.triangles_degenerate, 1);
  EXPECT_EQ(weld.vertices_unused, 1);
  EXPECT_EQ(weld.welded_of_original[4], -1);
}

TEST(CloseHoles, OpenBoxBecomesClosedWithKnownVolume) {
  WeldResult weld = WeldVertices(SplitBox(true));
  ASSERT_EQ(AnalyzeTopology(weld.mesh).boundary_edges, 4);
  // Dense weights: lower corners on pelvis, upper on spine1.
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(weld.mesh.V.rows(), kNumJoints);
  for (Eigen::Index v = 0; v < dense.rows(); ++v) {
    dense(v, weld.mesh.V(v, 1) > 0.5 ? kSpine1 : kPelvis) = 1;
  }
  TriMesh mesh = weld.mesh;
  const HoleFillReport r = CloseHoles(8, &mesh, &dense);
  EXPECT_EQ(r.holes_closed, 1);
  EXPECT_EQ(r.closed_loop_sizes, std::vector<int>{4});
  EXPECT_EQ(r.vertices_added, 1);
  EXPECT_EQ(r.triangles_added, 4);
  const MeshTopologyReport topo = AnalyzeTopology(mesh);
  EXPECT_TRUE(topo.closed_manifold()) << topo.Describe();
  EXPECT_EQ(topo.euler_characteristic, 2);
  EXPECT_NEAR(EnclosedVolume(mesh), 6.0, 1e-12);  // outward: the patch matches the rim
  EXPECT_EQ(mesh.V.row(8), Eigen::RowVector3d(1, 1, 1.5));
  EXPECT_DOUBLE_EQ(dense(8, kSpine1), 1.0);  // the centroid follows the rim's joint
}

TEST(CloseHoles, TriangleHoleNeedsNoVertexAndLargeHolesAreLeftOpen) {
  TriMesh tet;  // corner tetrahedron without its slanted face: one 3-loop
  tet.V.resize(4, 3);
  tet.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  tet.F.resize(3, 3);
  tet.F << 0, 2, 1, 0, 1, 3, 0, 3, 2;
  Eigen::MatrixXd dense = Eigen::MatrixXd::Ones(4, 1);
  TriMesh small = tet;
  EXPECT_EQ(CloseHoles(2, &small, &dense).skipped_loop_sizes, std::vector<int>{3});
  EXPECT_EQ(small.F.rows(), 3);
  const HoleFillReport r = CloseHoles(3, &tet, &dense);
  EXPECT_EQ(r.vertices_added, 0);
  EXPECT_EQ(r.triangles_added, 1);
  EXPECT_TRUE(AnalyzeTopology(tet).closed_manifold());
  EXPECT_NEAR(EnclosedVolume(tet), 1.0 / 6, 1e-12);
}

}  // namespace
}  // namespace aura
