#include "core/geometry/self_intersection.h"

#include <gtest/gtest.h>

#include <chrono>

#include "core/geometry/iso_surface.h"
#include "tests/geometry/test_meshes.h"

namespace aura {
namespace {

using testing_meshes::Merge;
using testing_meshes::UvSphere;

TEST(SelfIntersectionTest, ClosedSphereHasNone) {
  EXPECT_TRUE(FindSelfIntersections(UvSphere(Eigen::Vector3d(0.1, 0, 0), 0.5, 48, 24)).empty());
}

TEST(SelfIntersectionTest, MarchingTetrahedraSphereHasNone) {
  // Many thin triangles and flat fans: a test of false positives in near-coplanar neighbours.
  ScalarGrid g = MakeGrid(Eigen::Vector3d::Constant(-1.3), Eigen::Vector3d::Constant(1.3), 0.1);
  FillGrid(&g, [](const Eigen::Vector3d& p) { return p.norm() - 1.0; });
  const TriMesh m = ExtractIsoSurface(g, 0.0);
  EXPECT_TRUE(FindSelfIntersections(m).empty());
}

TEST(SelfIntersectionTest, InterpenetratingSpheresIntersectOnlyAcrossSpheres) {
  const TriMesh a = UvSphere(Eigen::Vector3d(0, 0, 0), 0.5, 32, 16);
  const TriMesh b = UvSphere(Eigen::Vector3d(0.6, 0.05, 0.02), 0.5, 32, 16);
  const auto pairs = FindSelfIntersections(Merge(a, b));
  ASSERT_FALSE(pairs.empty());
  for (const auto& [i, j] : pairs) {
    EXPECT_LT(i, a.F.rows());
    EXPECT_GE(j, a.F.rows());
  }
  // Moved apart they do not touch.
  const TriMesh far = UvSphere(Eigen::Vector3d(1.2, 0, 0), 0.5, 32, 16);
  EXPECT_TRUE(FindSelfIntersections(Merge(a, far)).empty());
}

TEST(SelfIntersectionTest, MaxPairsCapsTheOutput) {
  const TriMesh a = UvSphere(Eigen::Vector3d(0, 0, 0), 0.5, 32, 16);
  const TriMesh b = UvSphere(Eigen::Vector3d(0.6, 0.05, 0.02), 0.5, 32, 16);
  EXPECT_EQ(FindSelfIntersections(Merge(a, b), 5).size(), 5u);
}

TEST(SelfIntersectionTest, VertexPushedThroughTheOppositeSideIsFound) {
  TriMesh m = UvSphere(Eigen::Vector3d::Zero(), 0.5, 24, 12);
  m.V.row(0) << 0.01, 0.02, -0.8;  // the north pole, through the south cap
  const auto pairs = FindSelfIntersections(m);
  ASSERT_FALSE(pairs.empty());
  bool involves_pole_fan = false;
  for (const auto& [i, j] : pairs) {
    for (int f : {i, j}) involves_pole_fan |= (m.F.row(f).array() == 0).any();
  }
  EXPECT_TRUE(involves_pole_fan);
}

TEST(SelfIntersectionTest, EdgeNeighboursFoldedOntoEachOtherAreFound) {
  TriMesh m;
  m.V.resize(4, 3);
  m.V << 0, 0, 0, 1, 0, 0, 0.3, 1, 0, 0.6, 0.5, 0;
  m.F.resize(2, 3);
  m.F << 0, 1, 2, 1, 0, 3;  // share edge 0-1; vertex 3 lies in the plane on vertex 2's side
  EXPECT_EQ(FindSelfIntersections(m), (std::vector<std::pair<int, int>>{{0, 1}}));
  m.V.row(3) << 0.6, -0.5, 0;  // unfolded: a flat, valid pair
  EXPECT_TRUE(FindSelfIntersections(m).empty());
  m.V.row(3) << 0.6, 0.5, 0.2;  // a sharp but valid crease
  EXPECT_TRUE(FindSelfIntersections(m).empty());
}

TEST(SelfIntersectionTest, VertexNeighboursCrossingAwayFromTheSharedVertexAreFound) {
  TriMesh m;
  m.V.resize(5, 3);
  m.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0.5, 0.5, -0.5, 0.5, 0.5, 0.5;
  m.F.resize(2, 3);
  m.F << 0, 1, 2, 0, 3, 4;  // share vertex 0; edge 3-4 pierces the first triangle
  EXPECT_EQ(FindSelfIntersections(m).size(), 1u);
  m.V.row(3) << 0.5, 0.5, 0.1;  // both above z = 0: they meet only at vertex 0
  EXPECT_TRUE(FindSelfIntersections(m).empty());
  // Coplanar overlap of a fan folded over itself.
  m.V.row(3) << 0.5, 0.1, 0;
  m.V.row(4) << 0.1, 0.5, 0;
  EXPECT_EQ(FindSelfIntersections(m).size(), 1u);
}

// The time is printed, not asserted: aura-bench measures speed (tests run under sanitizers and
// on loaded machines).
TEST(SelfIntersectionTest, ThirtyThousandTrianglesOfAClosedSphereHaveNoIntersection) {
  const TriMesh m = UvSphere(Eigen::Vector3d::Zero(), 0.5, 150, 101);  // 30,000 faces
  ASSERT_EQ(m.F.rows(), 30000);
  const auto start = std::chrono::steady_clock::now();
  const auto pairs = FindSelfIntersections(m);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_TRUE(pairs.empty());
  std::printf("FindSelfIntersections: 30000 faces in %.3f s\n", seconds);
}

}  // namespace
}  // namespace aura
