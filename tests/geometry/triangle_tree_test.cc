#include "core/geometry/triangle_tree.h"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "tests/common/heap_counter.h"
#include "tests/geometry/test_meshes.h"


namespace aura {
namespace {

using testing_meshes::Cube;
using testing_meshes::UvSphere;
using V3 = Eigen::Vector3d;

// Brute force over all faces with the same point-triangle routine's contract: the reference
// for the tree's pruning.
double BruteForceDistance(const TriMesh& m, const V3& p) {
  // Sampling each triangle densely would be slow; instead use the tree of a one-face mesh per
  // face, which exercises only the per-triangle routine, never the pruning.
  double best = INFINITY;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    TriMesh one;
    one.V.resize(3, 3);
    for (int k = 0; k < 3; ++k) one.V.row(k) = m.V.row(m.F(f, k));
    one.F.resize(1, 3);
    one.F << 0, 1, 2;
    best = std::min(best, TriangleTree(one).ClosestPoint(p).distance);
  }
  return best;
}

TEST(TriangleTreeTest, ClosestPointOnTheUnitCube) {
  const TriangleTree tree(Cube());
  const ClosestPointResult top = tree.ClosestPoint(V3(0.3, 0.6, 2.0));
  EXPECT_NEAR(top.distance, 1.0, 1e-15);
  EXPECT_TRUE(top.point.isApprox(V3(0.3, 0.6, 1.0), 1e-15));
  EXPECT_TRUE(top.face == 2 || top.face == 3) << top.face;
  V3 rebuilt = V3::Zero();
  for (int k = 0; k < 3; ++k) rebuilt += top.barycentric[k] * Cube().V.row(Cube().F(top.face, k)).transpose();
  EXPECT_TRUE(rebuilt.isApprox(top.point, 1e-15));
  EXPECT_NEAR(top.barycentric.sum(), 1.0, 1e-15);

  const ClosestPointResult corner = tree.ClosestPoint(V3(2, 2, 2));
  EXPECT_NEAR(corner.distance, std::sqrt(3.0), 1e-15);
  EXPECT_TRUE(corner.point.isApprox(V3(1, 1, 1), 1e-15));
  const ClosestPointResult edge = tree.ClosestPoint(V3(1.5, 1.5, 0.25));
  EXPECT_NEAR(edge.distance, std::sqrt(0.5), 1e-15);
  EXPECT_TRUE(edge.point.isApprox(V3(1, 1, 0.25), 1e-15));
}

TEST(TriangleTreeTest, SignedDistanceOfTheUnitCube) {
  const TriangleTree tree(Cube());
  EXPECT_NEAR(tree.SignedDistance(V3(0.5, 0.5, 0.5)), -0.5, 1e-15);
  EXPECT_NEAR(tree.SignedDistance(V3(0.2, 0.5, 0.5)), -0.2, 1e-15);
  EXPECT_NEAR(tree.SignedDistance(V3(0.95, 0.95, 0.5)), -0.05, 1e-15);  // near an edge
  EXPECT_NEAR(tree.SignedDistance(V3(0.9, 0.9, 0.9)), -0.1, 1e-15);     // near a corner
  EXPECT_NEAR(tree.SignedDistance(V3(-1, 0.5, 0.5)), 1.0, 1e-15);
  EXPECT_NEAR(tree.SignedDistance(V3(2, 2, 2)), std::sqrt(3.0), 1e-15);  // vertex region
  EXPECT_NEAR(tree.SignedDistance(V3(1.5, -0.5, 0.5)), std::sqrt(0.5), 1e-15);  // edge region
  EXPECT_NEAR(tree.SignedDistance(V3(-0.1, -0.1, -0.1)), std::sqrt(0.03), 1e-15);
  EXPECT_EQ(tree.SignedDistance(V3(1, 0.5, 0.5)), 0.0);  // on the surface
}

TEST(TriangleTreeTest, WindingNumberOfClosedAndOpenCube) {
  const TriangleTree closed(Cube());
  EXPECT_NEAR(closed.WindingNumber(V3(0.5, 0.5, 0.5)), 1.0, 1e-12);
  EXPECT_NEAR(closed.WindingNumber(V3(0.99, 0.01, 0.4)), 1.0, 1e-12);
  EXPECT_NEAR(closed.WindingNumber(V3(1.5, 0.5, 0.5)), 0.0, 1e-12);
  EXPECT_NEAR(closed.WindingNumber(V3(-3, 7, 2)), 0.0, 1e-12);
  // Without its top the cube misses the solid angle 4 pi / 6 that the top subtends at the
  // centre, by symmetry.
  TriMesh open = Cube();
  Triangles F(10, 3);
  F << open.F.topRows(2), open.F.bottomRows(8);
  open.F = F;
  EXPECT_NEAR(TriangleTree(open).WindingNumber(V3(0.5, 0.5, 0.5)), 5.0 / 6.0, 1e-12);
}

TEST(TriangleTreeTest, SphereDistancesMatchBruteForceAndSignsMatchWinding) {
  const TriMesh m = UvSphere(V3(0.1, -0.2, 0.05), 0.5, 24, 12);
  const TriangleTree tree(m);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const V3 p(u(rng), u(rng), u(rng));
    const double d = tree.SignedDistance(p);
    EXPECT_NEAR(std::abs(d), BruteForceDistance(m, p), 1e-12) << p.transpose();
    const double w = tree.WindingNumber(p);
    EXPECT_NEAR(w, d < 0 ? 1.0 : 0.0, 1e-9) << p.transpose();
    // Against the analytic sphere: the inscribed polyhedron differs by at most its sag.
    const double sag = 0.5 * (1.0 - std::cos(std::numbers::pi / 12));
    EXPECT_NEAR(d, (p - V3(0.1, -0.2, 0.05)).norm() - 0.5, sag);
  }
}

TEST(TriangleTreeTest, UpperBoundPrunesWithoutChangingTheAnswer) {
  const TriangleTree tree(UvSphere(V3::Zero(), 0.5, 32, 16));
  const V3 p(0.3, 0.7, -0.2);
  const ClosestPointResult exact = tree.ClosestPoint(p);
  EXPECT_EQ(tree.ClosestPoint(p, exact.distance).distance, exact.distance);
  EXPECT_EQ(tree.ClosestPoint(p, 10.0).distance, exact.distance);
}

TEST(TriangleTreeTest, RefitFollowsMovedVertices) {
  TriangleTree tree(Cube());
  Vertices moved = Cube().V;
  moved.rowwise() += Eigen::RowVector3d(1, 2, 3);
  tree.Refit(moved);
  EXPECT_NEAR(tree.SignedDistance(V3(1.5, 2.5, 3.5)), -0.5, 1e-15);
  EXPECT_NEAR(tree.SignedDistance(V3(0.5, 0.5, 0.5)), std::sqrt(0.25 + 2.25 + 6.25), 1e-12);  // to corner (1, 2, 3)
  EXPECT_NEAR(tree.WindingNumber(V3(1.5, 2.5, 3.5)), 1.0, 1e-12);
  // Scaled by 2 about the origin: the new centre is 1 deep.
  tree.Refit(2.0 * Cube().V);
  EXPECT_NEAR(tree.SignedDistance(V3(1, 1, 1)), -1.0, 1e-15);
}

TEST(TriangleTreeTest, QueriesAllocateNothing) {
  const TriangleTree tree(UvSphere(V3::Zero(), 0.5, 64, 32));
  volatile double sink = 0;
  const testing_heap::AllocationCounter allocations;
  for (int i = 0; i < 100; ++i) {
    const V3 p(0.01 * i - 0.5, 0.3, 0.1);
    sink = sink + tree.SignedDistance(p) + tree.ClosestPoint(p).distance + tree.WindingNumber(p);
  }
  EXPECT_EQ(allocations.count(), 0);
}

TEST(TriangleTreeTest, BoundedQueryReportsFartherThanTheBound) {
  const TriangleTree tree(UvSphere(V3::Zero(), 0.5, 32, 16));
  const V3 far(0.0, 0.0, 2.0), near(0.1, 0.05, 0.52);
  const double d_far = tree.SignedDistance(far), d_near = tree.SignedDistance(near);
  double d = 123.0;
  EXPECT_FALSE(tree.SignedDistanceWithin(far, 0.5 * d_far, &d));
  EXPECT_EQ(d, 123.0);
  ClosestPointResult closest;
  EXPECT_FALSE(tree.SignedDistanceWithin(far, 0.5 * d_far, &d, &closest));
  EXPECT_EQ(closest.face, -1);
  const ClosestPointResult none = tree.ClosestPoint(far, 0.5 * d_far);
  EXPECT_EQ(none.face, -1);
  EXPECT_EQ(none.distance, INFINITY);
  ASSERT_TRUE(tree.SignedDistanceWithin(near, 0.1, &d, &closest));
  EXPECT_EQ(d, d_near);
  EXPECT_GE(closest.face, 0);
  ASSERT_TRUE(tree.SignedDistanceWithin(V3(0.05, -0.1, 0.1), 1.0, &d));  // inside: negative
  EXPECT_LT(d, 0.0);
  // A bound equal to the true distance still finds it.
  EXPECT_TRUE(tree.SignedDistanceWithin(far, std::abs(d_far), &d));
  EXPECT_EQ(d, d_far);
}

TEST(TriangleTreeTest, RefitMatchesAFreshTreeOnADeformedSphere) {
  // Pseudo-normals are computed from the refitted vertices at query time: after a non-rigid
  // deformation the refitted tree must give exactly the distances of a tree built on it.
  const TriMesh rest = UvSphere(V3::Zero(), 0.5, 24, 12);
  TriangleTree tree(rest);
  TriMesh bent = rest;
  for (Eigen::Index v = 0; v < bent.V.rows(); ++v) {
    const double y = bent.V(v, 1);
    bent.V(v, 0) += 0.3 * y * y;  // bend
    bent.V(v, 2) *= 1.0 + 0.5 * y;  // taper
  }
  tree.Refit(bent.V);
  const TriangleTree fresh(bent);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.9, 0.9);
  for (int trial = 0; trial < 300; ++trial) {
    const V3 p(u(rng), u(rng), u(rng));
    const double d = tree.SignedDistance(p);
    EXPECT_EQ(d, fresh.SignedDistance(p)) << p.transpose();
    EXPECT_NEAR(tree.WindingNumber(p), d < 0 ? 1.0 : 0.0, 1e-9) << p.transpose();
  }
}

TEST(TriangleTreeTest, RefitAllocatesNothing) {
  TriangleTree tree(UvSphere(V3::Zero(), 0.5, 64, 32));
  Vertices moved = UvSphere(V3::Zero(), 0.5, 64, 32).V * 1.1;
  const testing_heap::AllocationCounter allocations;
  tree.Refit(moved);
  EXPECT_EQ(allocations.count(), 0);
}

}  // namespace
}  // namespace aura
