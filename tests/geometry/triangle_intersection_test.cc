#include "core/geometry/triangle_intersection.h"

#include <gtest/gtest.h>

namespace aura {
namespace {

using V3 = Eigen::Vector3d;
constexpr double kEps = 1e-9;

TEST(TriangleIntersectionTest, CrossingTrianglesIntersect) {
  // The unit right triangle in z = 0 pierced by a vertical triangle through (0.25, 0.25).
  EXPECT_TRUE(TrianglesIntersect(V3(0, 0, 0), V3(1, 0, 0), V3(0, 1, 0), V3(0.25, 0.25, -1),
                                 V3(0.25, 0.25, 1), V3(2, 2, 0.5), kEps));
}

TEST(TriangleIntersectionTest, SeparatedOrMissingTrianglesDoNot) {
  // Parallel planes 1e-3 apart.
  EXPECT_FALSE(TrianglesIntersect(V3(0, 0, 0), V3(1, 0, 0), V3(0, 1, 0), V3(0, 0, 1e-3),
                                  V3(1, 0, 1e-3), V3(0, 1, 1e-3), kEps));
  // The second triangle crosses z = 0 only beyond the hypotenuse x + y = 1.
  EXPECT_FALSE(TrianglesIntersect(V3(0, 0, 0), V3(1, 0, 0), V3(0, 1, 0), V3(0.6, 0.6, -1),
                                  V3(0.6, 0.6, 1), V3(2, 2, 0), kEps));
}

TEST(TriangleIntersectionTest, TouchingCountsAsIntersecting) {
  // A vertex of the second triangle exactly on the first one's interior.
  EXPECT_TRUE(TrianglesIntersect(V3(0, 0, 0), V3(1, 0, 0), V3(0, 1, 0), V3(0.2, 0.2, 0),
                                 V3(0.2, 0.2, 1), V3(0.5, 0.0, 1), kEps));
}

TEST(TriangleIntersectionTest, CoplanarOverlapAndSeparation) {
  EXPECT_TRUE(TrianglesIntersect(V3(0, 0, 0), V3(1, 0, 0), V3(0, 1, 0), V3(0.5, 0.5, 0),
                                 V3(-0.5, 0.5, 0), V3(0.5, -0.5, 0), kEps));
  // One triangle strictly inside the other: no edge crossings, containment only.
  EXPECT_TRUE(TrianglesIntersect(V3(0, 0, 0), V3(1, 0, 0), V3(0, 1, 0), V3(0.1, 0.1, 0),
                                 V3(0.2, 0.1, 0), V3(0.1, 0.2, 0), kEps));
  EXPECT_FALSE(TrianglesIntersect(V3(0, 0, 0), V3(1, 0, 0), V3(0, 1, 0), V3(0.6, 0.6, 0),
                                  V3(1.6, 0.6, 0), V3(0.6, 1.6, 0), kEps));
}

TEST(TriangleIntersectionTest, SegmentAgainstTriangle) {
  const V3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_TRUE(SegmentIntersectsTriangle(V3(0.2, 0.2, -1), V3(0.2, 0.2, 1), a, b, c, kEps));
  EXPECT_FALSE(SegmentIntersectsTriangle(V3(0.6, 0.6, -1), V3(0.6, 0.6, 1), a, b, c, kEps));
  EXPECT_FALSE(SegmentIntersectsTriangle(V3(0.2, 0.2, 0.1), V3(0.2, 0.2, 1), a, b, c, kEps));
  // In the plane: crossing an edge, and fully outside.
  EXPECT_TRUE(SegmentIntersectsTriangle(V3(-1, 0.3, 0), V3(2, 0.3, 0), a, b, c, kEps));
  EXPECT_FALSE(SegmentIntersectsTriangle(V3(-1, 2, 0), V3(2, 2, 0), a, b, c, kEps));
}

}  // namespace
}  // namespace aura
