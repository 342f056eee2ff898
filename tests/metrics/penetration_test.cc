#include "core/metrics/penetration.h"

#include <gtest/gtest.h>

#include "tests/metrics/test_shapes.h"

namespace aura::metrics {
namespace {

using testing::Cube;
using testing::Translated;
using testing::UvSphere;

// Two r = 0.5 spheres along z, centres 0.95 apart: they overlap by 5 cm, and A's +z pole
// (vertex 0) sits 5 cm inside B's true sphere. B's polyhedron is inscribed, so the pole's depth
// to it is a hair under 5 cm (the polar fan tilts by half a stack angle: cos(pi/128) ~ 0.9997).
TEST(Penetration, OverlappingSpheresGiveTheOverlapDepth) {
  const TriMesh a = UvSphere(Eigen::Vector3d::Zero(), 0.5, 64, 64);
  const TriMesh b = UvSphere(Eigen::Vector3d(0, 0, 0.95), 0.5, 64, 64);
  PosedSkin skin_a(a), skin_b(b);
  PairDistances scratch;
  const PenetrationResult r = MeasurePenetration(&skin_a, &skin_b, &scratch);
  EXPECT_NEAR(r.a_in_b_m, 0.05, 1e-4);
  EXPECT_NEAR(r.b_in_a_m, 0.05, 1e-4);
  EXPECT_NEAR(r.max_depth_m(), 0.05, 1e-4);
  EXPECT_EQ(r.a_vertex, 0);  // A's +z pole
  EXPECT_EQ(r.b_vertex, 1);  // B's -z pole
}

TEST(Penetration, SeparatedSpheresGiveZero) {
  PosedSkin skin_a(UvSphere(Eigen::Vector3d::Zero(), 0.5, 32, 32));
  PosedSkin skin_b(UvSphere(Eigen::Vector3d(0, 0, 1.05), 0.5, 32, 32));
  PairDistances scratch;
  const PenetrationResult r = MeasurePenetration(&skin_a, &skin_b, &scratch);
  EXPECT_EQ(r.max_depth_m(), 0.0);
  EXPECT_EQ(r.a_vertex, -1);
  EXPECT_EQ(r.b_vertex, -1);
  // Every vertex is outside the partner's box: all prefiltered.
  for (double d : scratch.a_to_b) EXPECT_EQ(d, kFar);
}

// A 0.5 cube poking 10 cm into the unit cube through its x = 1 face, centred in y and z: its
// four x = 0.9 corners are 10 cm from that face and 25 cm from the others. Exact.
TEST(Penetration, CubePokingIntoCubeHasExactDepth) {
  PosedSkin big(Cube(1.0, Eigen::Vector3d::Zero()));
  PosedSkin small(Cube(0.5, Eigen::Vector3d(0.9, 0.25, 0.25)));
  PairDistances scratch;
  const PenetrationResult r = MeasurePenetration(&big, &small, &scratch);
  EXPECT_NEAR(r.b_in_a_m, 0.1, 1e-12);
  EXPECT_EQ(r.a_in_b_m, 0.0);  // no corner of the big cube is inside the small one
}

// Linear blend skinning can fold a posed skin through itself (a bent, twisted waist), where the
// pseudo-normal sign fails: here the unit cube's y = 1 face is pushed through to y = -0.5, so a
// point 10 cm above the y = 0 face is outside everything (winding number 0) while its closest
// feature's normal calls it 10 cm inside. Deep verdicts are confirmed with the winding number;
// shallow ones (1 mm) keep the pseudo-normal's answer.
TEST(Penetration, FoldedSkinDoesNotSwallowPointsOutsideIt) {
  const TriMesh rest = Cube(1.0, Eigen::Vector3d::Zero());
  PosedSkin folded(rest);
  Vertices V = rest.V;
  for (int i : {2, 3, 6, 7}) V(i, 1) = -0.5;
  folded.Update(V);
  folded.RefitTree();
  Vertices points(2, 3);
  points << 0.5, 0.1, 0.5, 0.5, 0.001, 0.5;
  std::vector<double> d;
  SignedDistancesNear(points, folded, 1.0, &d);
  EXPECT_NEAR(d[0], 0.1, 1e-12);
  EXPECT_NEAR(d[1], -0.001, 1e-12);
}

TEST(Penetration, FaceToFaceTouchingIsNotPenetration) {
  PosedSkin a(Cube(1.0, Eigen::Vector3d::Zero()));
  PosedSkin b(Cube(1.0, Eigen::Vector3d(1.0, 0.0, 0.0)));
  PairDistances scratch;
  EXPECT_NEAR(MeasurePenetration(&a, &b, &scratch).max_depth_m(), 0.0, 1e-12);
}

// Per-frame use: one tree per topology, refitted with the posed vertices, must answer exactly
// as a tree built on those vertices.
TEST(Penetration, RefittedSkinMatchesFreshlyBuiltOne) {
  const TriMesh a = UvSphere(Eigen::Vector3d::Zero(), 0.5, 40, 40);
  TriMesh b = UvSphere(Eigen::Vector3d(0, 0, 2.0), 0.5, 40, 40);
  PosedSkin skin_a(a), skin_b(b);
  PairDistances scratch;
  ASSERT_EQ(MeasurePenetration(&skin_a, &skin_b, &scratch).max_depth_m(), 0.0);
  // Frame 2: B moves 1.03 m down (overlap 3 cm) and is squashed a little along x.
  Vertices posed = Translated(b.V, Eigen::Vector3d(0, 0, -1.03));
  posed.col(0) *= 0.9;
  skin_b.Update(posed);
  const PenetrationResult refit = MeasurePenetration(&skin_a, &skin_b, &scratch);
  b.V = posed;
  PosedSkin fresh_b(b);
  const PenetrationResult fresh = MeasurePenetration(&skin_a, &fresh_b, &scratch);
  EXPECT_NEAR(refit.a_in_b_m, fresh.a_in_b_m, 1e-12);
  EXPECT_NEAR(refit.b_in_a_m, fresh.b_in_a_m, 1e-12);
  EXPECT_NEAR(refit.max_depth_m(), 0.03, 1e-3);
}

TEST(Penetration, MaxDepthOfSignedDistances) {
  const std::vector<double> d = {0.3, -0.02, kFar, -0.05, 0.0};
  int vertex = -2;
  EXPECT_DOUBLE_EQ(MaxDepth(d, &vertex), 0.05);
  EXPECT_EQ(vertex, 3);
  const std::vector<double> outside = {0.1, kFar};
  EXPECT_EQ(MaxDepth(outside, &vertex), 0.0);
  EXPECT_EQ(vertex, -1);
}

}  // namespace
}  // namespace aura::metrics
