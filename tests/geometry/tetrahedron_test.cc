#include "core/geometry/tetrahedron.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace aura {
namespace {

using V3 = Eigen::Vector3d;
const V3 kO(0, 0, 0), kX(1, 0, 0), kY(0, 1, 0), kZ(0, 0, 1);

TEST(TetrahedronTest, CornerTetrahedronHasVolumeOneSixth) {
  EXPECT_NEAR(SignedVolume(kO, kX, kY, kZ), 1.0 / 6.0, 1e-16);
  // Swapping two vertices or reflecting the points flips the sign.
  EXPECT_NEAR(SignedVolume(kO, kY, kX, kZ), -1.0 / 6.0, 1e-16);
  const V3 m(-1, 1, 1);  // reflection x -> -x
  EXPECT_NEAR(SignedVolume(kO, kX.cwiseProduct(m), kY, kZ), -1.0 / 6.0, 1e-16);
  EXPECT_NEAR(SignedVolume(V3(1, 2, 3), V3(3, 2, 3), V3(1, 5, 3), V3(1, 2, 7)), 2 * 3 * 4 / 6.0,
              1e-13);
}

TEST(TetrahedronTest, BarycentricOfVerticesAndCentroid) {
  EXPECT_TRUE(Barycentric(kO, kO, kX, kY, kZ).isApprox(Eigen::Vector4d(1, 0, 0, 0)));
  EXPECT_TRUE(Barycentric(kX, kO, kX, kY, kZ).isApprox(Eigen::Vector4d(0, 1, 0, 0)));
  EXPECT_TRUE(Barycentric(kY, kO, kX, kY, kZ).isApprox(Eigen::Vector4d(0, 0, 1, 0)));
  EXPECT_TRUE(Barycentric(kZ, kO, kX, kY, kZ).isApprox(Eigen::Vector4d(0, 0, 0, 1)));
  const V3 centroid = (kO + kX + kY + kZ) / 4.0;
  EXPECT_TRUE(Barycentric(centroid, kO, kX, kY, kZ).isApprox(Eigen::Vector4d::Constant(0.25)));
  // (x, y, z) in the corner tetrahedron has weights (1 - x - y - z, x, y, z), also for an
  // inverted vertex order, and reconstructs the point.
  const V3 p(0.1, 0.2, 0.3);
  const Eigen::Vector4d w = Barycentric(p, kO, kY, kX, kZ);
  EXPECT_TRUE(w.isApprox(Eigen::Vector4d(0.4, 0.2, 0.1, 0.3)));
  EXPECT_TRUE((w[0] * kO + w[1] * kY + w[2] * kX + w[3] * kZ).isApprox(p));
}

TEST(TetrahedronTest, ContainsPointUsesTheTolerance) {
  EXPECT_TRUE(ContainsPoint(Barycentric(V3(0.1, 0.1, 0.1), kO, kX, kY, kZ), 0.0));
  EXPECT_FALSE(ContainsPoint(Barycentric(V3(0.5, 0.5, 0.5), kO, kX, kY, kZ), 0.0));
  const Eigen::Vector4d just_outside = Barycentric(V3(-1e-9, 0.2, 0.2), kO, kX, kY, kZ);
  EXPECT_FALSE(ContainsPoint(just_outside, 0.0));
  EXPECT_TRUE(ContainsPoint(just_outside, 1e-6));
}

TEST(TetrahedronTest, MinSignedVolumeFindsTheInvertedElement) {
  Vertices V(5, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -2;
  Tetrahedra T(2, 4);
  T << 0, 1, 2, 3, 0, 1, 2, 4;  // the second lies below z = 0 with the same order: inverted
  EXPECT_NEAR(MinSignedVolume(V, T), -2.0 / 6.0, 1e-15);
  T.row(1) << 0, 2, 1, 4;
  EXPECT_NEAR(MinSignedVolume(V, T), 1.0 / 6.0, 1e-15);
  EXPECT_EQ(MinSignedVolume(V, Tetrahedra(0, 4)), std::numeric_limits<double>::infinity());
}

TEST(TetrahedronTest, QualityOfRegularAndCornerTetrahedra) {
  // Regular tetrahedron on alternate cube corners, edge sqrt(2).
  const V3 a(1, 1, 1), b(1, -1, -1), c(-1, 1, -1), d(-1, -1, 1);
  EXPECT_NEAR(RadiusEdgeRatio(a, b, c, d), std::sqrt(6.0) / 4.0, 1e-14);
  EXPECT_NEAR(MinDihedralAngleDeg(a, b, c, d), std::acos(1.0 / 3.0) * 180.0 / std::numbers::pi, 1e-10);
  // Corner tetrahedron: circumcentre (1/2,1/2,1/2), R = sqrt(3)/2, shortest edge 1; dihedral
  // angles are 90 at the axis edges and acos(1/sqrt(3)) = 54.74 at the slanted face.
  EXPECT_NEAR(RadiusEdgeRatio(kO, kX, kY, kZ), std::sqrt(3.0) / 2.0, 1e-14);
  EXPECT_NEAR(MinDihedralAngleDeg(kO, kX, kY, kZ), std::acos(1.0 / std::sqrt(3.0)) * 180.0 / std::numbers::pi,
              1e-10);
  // A sliver (square corners, one lifted slightly) has a fine radius-edge ratio, since its
  // vertices are nearly concyclic, but a dihedral angle near 0: why both measures exist.
  const V3 lifted(1, 1, 1e-3);
  EXPECT_LT(RadiusEdgeRatio(kO, kX, kY, lifted), 1.0);
  EXPECT_LT(MinDihedralAngleDeg(kO, kX, kY, lifted), 1.0);
  // A cap (a vertex just above the opposite face's interior) has a huge circumsphere.
  EXPECT_GT(RadiusEdgeRatio(kO, kX, kY, V3(0.3, 0.3, 1e-3)), 10.0);
  // Coplanar points.
  EXPECT_EQ(RadiusEdgeRatio(kO, kX, kY, V3(1, 1, 0)), std::numeric_limits<double>::infinity());
  EXPECT_EQ(MinDihedralAngleDeg(kO, kX, kY, V3(1, 1, 0)), 0.0);
}

}  // namespace
}  // namespace aura

namespace aura {
namespace {

// The locator must give Barycentric + ContainsPoint's answer: same inside/outside decision
// and the same coordinates, on random points around random (also inverted) tetrahedra.
TEST(TetrahedronLocatorTest, AgreesWithBarycentricAndContainsPoint) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  const auto random_point = [&] { return Eigen::Vector3d(u(rng), u(rng), u(rng)); };
  int inside = 0, outside = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::Vector3d a = random_point(), b = random_point(), c = random_point(),
                          d = random_point();
    const TetrahedronLocator locator(a, b, c, d, 1e-9);
    for (int k = 0; k < 10; ++k) {
      const Eigen::Vector3d p = 0.5 * random_point();
      const Eigen::Vector4d reference = Barycentric(p, a, b, c, d);
      Eigen::Vector4d got = Eigen::Vector4d::Constant(-7);
      const bool located = locator.Locate(p, &got);
      ASSERT_EQ(located, ContainsPoint(reference, 1e-9)) << trial << " " << k;
      if (located) {
        ++inside;
        EXPECT_TRUE(got.isApprox(reference, 1e-9));
      } else {
        ++outside;
        EXPECT_EQ(got, Eigen::Vector4d::Constant(-7));  // untouched
      }
    }
  }
  EXPECT_GT(inside, 500);  // both branches were exercised
  EXPECT_GT(outside, 500);
}

TEST(TetrahedronLocatorTest, FacesCountWithinTheToleranceAndDegenerateHoldsNothing) {
  const Eigen::Vector3d o(0, 0, 0), x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  Eigen::Vector4d b = Eigen::Vector4d::Zero();
  const TetrahedronLocator corner(o, x, y, z, 1e-9);
  EXPECT_TRUE(corner.Locate({0.1, 0.2, 0.3}, &b));
  EXPECT_TRUE(b.isApprox(Eigen::Vector4d(0.4, 0.1, 0.2, 0.3), 1e-14));
  EXPECT_TRUE(corner.Locate({0, 0.2, 0.3}, &b));       // on a face
  EXPECT_TRUE(corner.Locate({-1e-12, 0.2, 0.3}, &b));  // roundoff outside
  EXPECT_FALSE(corner.Locate({-1e-6, 0.2, 0.3}, &b));
  const TetrahedronLocator inverted(o, y, x, z, 1e-9);  // same tet, negative orientation
  EXPECT_TRUE(inverted.Locate({0.1, 0.2, 0.3}, &b));
  EXPECT_TRUE(b.isApprox(Eigen::Vector4d(0.4, 0.2, 0.1, 0.3), 1e-14));
  const TetrahedronLocator flat(o, x, y, Eigen::Vector3d(1, 1, 0), 1e-9);
  EXPECT_FALSE(flat.Locate({0.2, 0.2, 0}, &b));
}

}  // namespace
}  // namespace aura
