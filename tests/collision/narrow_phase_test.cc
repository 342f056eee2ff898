// Point location in a posed aura part: the exact barycentric test, its tolerance on faces,
// and the rule that picks one tet where several hold the point.
#include "core/collision/narrow_phase.h"

#include <gtest/gtest.h>

#include "core/collision/collision_model.h"
#include "core/geometry/tetrahedron.h"
#include "tests/collision/test_characters.h"

namespace aura {
namespace {

using testing_collision::MakeCharacter;
using V3 = Eigen::Vector3d;

// The unit corner tet (0, e_x, e_y, e_z), posed at rest (pelvis at the origin, so the world
// frame is the character frame). Vertex 0 doubles as the one skin vertex.
struct OneTet {
  CharacterModel model;
  PosedCharacter posed;
  explicit OneTet(CharacterModel m) : model(std::move(m)), posed(BuildCollisionModel(model)) {
    PoseCharacter(model, Pose::Rest(model.body.skeleton), &posed);
  }
  TetHit Locate(const V3& p) const {
    TetHit hit;
    LocateInPart(model.aura, posed, kPartPelvis, p, &hit);
    return hit;
  }
};

CharacterModel UnitTet() {
  Vertices V(4, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  return MakeCharacter(V, {Eigen::Vector4i(0, 1, 2, 3)}, 1, Eigen::Vector4d(0, 1, 1, 1),
                       {kPelvis, kPelvis, kPelvis, kPelvis});
}

TEST(NarrowPhaseTest, SingleTetrahedronInsideOutsideAndOnFaces) {
  const OneTet tet(UnitTet());
  const TetHit inside = tet.Locate(V3(0.1, 0.2, 0.3));
  ASSERT_TRUE(inside.found());
  EXPECT_EQ(inside.tet, 0);
  EXPECT_TRUE(inside.barycentric.isApprox(Eigen::Vector4d(0.4, 0.1, 0.2, 0.3), 1e-14));

  EXPECT_FALSE(tet.Locate(V3(1, 1, 1)).found());
  EXPECT_FALSE(tet.Locate(V3(-0.1, 0.2, 0.3)).found());
  EXPECT_FALSE(tet.Locate(V3(0.4, 0.4, 0.4)).found());  // beyond the slanted face

  // On the slanted face, on a coordinate face, on an edge, at a vertex: all inside.
  const TetHit slanted = tet.Locate(V3(1.0 / 3, 1.0 / 3, 1.0 / 3));
  ASSERT_TRUE(slanted.found());
  EXPECT_NEAR(slanted.barycentric[0], 0, 1e-15);
  EXPECT_TRUE(tet.Locate(V3(0, 0.2, 0.3)).found());
  EXPECT_TRUE(tet.Locate(V3(0.5, 0.5, 0)).found());
  EXPECT_TRUE(tet.Locate(V3(0, 0, 1)).found());

  // The tolerance is roundoff-sized: 1e-12 outside a face still counts, 1e-6 does not.
  EXPECT_TRUE(tet.Locate(V3(-1e-12, 0.2, 0.3)).found());
  EXPECT_FALSE(tet.Locate(V3(-1e-6, 0.2, 0.3)).found());
  EXPECT_FALSE(tet.Locate(V3(0.4, 0.3, 0.3 + 1e-6)).found());
}

TEST(NarrowPhaseTest, BarycentricsReproduceThePointAfterATranslation) {
  OneTet tet(UnitTet());
  Pose pose = Pose::Rest(tet.model.body.skeleton);
  pose.root_position = V3(2, -1, 0.5);
  PoseCharacter(tet.model, pose, &tet.posed);
  const V3 p = V3(2.1, -0.7, 0.6);
  const TetHit hit = tet.Locate(p);
  ASSERT_TRUE(hit.found());
  V3 rebuilt = V3::Zero();
  for (int k = 0; k < 4; ++k) {
    rebuilt += hit.barycentric[k] * tet.posed.aura_world.row(tet.model.aura.T(0, k)).transpose();
  }
  EXPECT_TRUE(rebuilt.isApprox(p, 1e-14));
  EXPECT_NEAR(hit.barycentric.sum(), 1, 1e-14);
  EXPECT_FALSE(tet.Locate(V3(0.1, 0.2, 0.3)).found());  // the old place is empty now
}

// Three tets that all hold p = (0.2, 0.2, 0.2): tet 0 barely (p near its face), tet 1 deeply,
// tet 2 an exact copy of tet 1 (a tie), and tet 1 in another part than tet 0.
TEST(NarrowPhaseTest, OverlappingTetsResolveToTheDeepestThenTheLowerIndex) {
  Vertices V(9, 3);
  V << 0, 0, 0,                                     // 0: skin vertex (unused here)
      0.19, 0, 0, 1, 0, 0, 0.19, 1, 0, 0.19, 0, 1,  // tet 0: p is 0.01 from its x face
      -1, -1, -1, 3, -1, -1, -1, 3, -1;             // tets 1-2 with vertex 0 below
  V.row(8) << -1, -1, 3;
  std::vector<Eigen::Vector4i> tets = {{1, 2, 3, 4}, {5, 6, 7, 8}, {5, 6, 7, 8}};
  // Tet 0 is in the pelvis part, tets 1-2 in the left-hand part.
  std::vector<int> joints = {kPelvis,    kPelvis,    kPelvis,    kPelvis,   kPelvis,
                             kLeftWrist, kLeftWrist, kLeftWrist, kLeftWrist};
  const CharacterModel model = MakeCharacter(V, tets, 1, Eigen::VectorXd::Zero(9), joints);
  PosedCharacter posed(BuildCollisionModel(model));
  PoseCharacter(model, Pose::Rest(model.body.skeleton), &posed);
  ASSERT_EQ(model.aura.tet_part[0], kPartPelvis);
  ASSERT_EQ(model.aura.tet_part[1], kPartLeftHand);

  const V3 p(0.2, 0.2, 0.2);
  for (int t = 0; t < 3; ++t) {
    const auto x = [&](int k) { return V.row(tets[t][k]).transpose().eval(); };
    ASSERT_TRUE(ContainsPoint(Barycentric(p, x(0), x(1), x(2), x(3)), 0)) << t;
  }
  const uint16_t both = (1u << kPartPelvis) | (1u << kPartLeftHand);
  const TetHit hit = LocateInParts(model.aura, posed, both, p);
  EXPECT_EQ(hit.tet, 1);  // deepest; its copy (tet 2) loses the tie by index
  EXPECT_NEAR(hit.barycentric.minCoeff(), 0.1, 1e-14);  // (1.2, 1.2, 1.2) / 4 from its corner

  // Restricted to the pelvis part, the shallow tet is the only candidate.
  EXPECT_EQ(LocateInParts(model.aura, posed, 1u << kPartPelvis, p).tet, 0);
}

TEST(NarrowPhaseTest, PointOnASharedFaceGoesToTheLowerTet) {
  // The Kuhn split of the unit cube: the main diagonal is shared by all six tets, and the
  // plane x = y holds the face shared by tets 0 (x >= y >= z) and 2 (y >= x >= z).
  Vertices V(8, 3);
  for (int c = 0; c < 8; ++c) V.row(c) << (c & 1), (c >> 1) & 1, (c >> 2) & 1;
  const std::array<int, 8> corners = {0, 1, 2, 3, 4, 5, 6, 7};
  std::vector<Eigen::Vector4i> tets = testing_collision::KuhnTets(corners, V);
  const CharacterModel model =
      MakeCharacter(V, tets, 1, Eigen::VectorXd::Zero(8), std::vector<int>(8, kPelvis));
  PosedCharacter posed(BuildCollisionModel(model));
  PoseCharacter(model, Pose::Rest(model.body.skeleton), &posed);

  TetHit on_face;
  LocateInPart(model.aura, posed, kPartPelvis, V3(0.6, 0.6, 0.2), &on_face);
  EXPECT_EQ(on_face.tet, 0);
  EXPECT_NEAR(on_face.barycentric.minCoeff(), 0, 1e-15);
  TetHit inside;  // y > x > z: strictly inside tet 2 only
  LocateInPart(model.aura, posed, kPartPelvis, V3(0.5, 0.7, 0.2), &inside);
  EXPECT_EQ(inside.tet, 2);
  EXPECT_GT(inside.barycentric.minCoeff(), 0);
}

// WalkToPoint through the Kuhn cube: from any tet to the one that holds the point, and a
// not-found hit when the point is outside the mesh or the walk is cut short.
TEST(NarrowPhaseTest, WalkReachesTheTetThatHoldsThePoint) {
  Vertices V(8, 3);
  for (int c = 0; c < 8; ++c) V.row(c) << (c & 1), (c >> 1) & 1, (c >> 2) & 1;
  const std::array<int, 8> corners = {0, 1, 2, 3, 4, 5, 6, 7};
  const CharacterModel model = MakeCharacter(V, testing_collision::KuhnTets(corners, V), 1,
                                             Eigen::VectorXd::Zero(8),
                                             std::vector<int>(8, kPelvis));
  PosedCharacter posed(BuildCollisionModel(model));
  PoseCharacter(model, Pose::Rest(model.body.skeleton), &posed);
  // Points strictly inside one tet each (distinct coordinates, so no shared face).
  const std::vector<V3> points = {{0.7, 0.5, 0.2}, {0.2, 0.5, 0.7}, {0.5, 0.7, 0.2},
                                  {0.2, 0.7, 0.5}, {0.7, 0.2, 0.5}, {0.5, 0.2, 0.7}};
  for (const V3& p : points) {
    TetHit expected;
    LocateInPart(model.aura, posed, kPartPelvis, p, &expected);
    ASSERT_TRUE(expected.found());
    for (int start = 0; start < 6; ++start) {
      const TetHit hit = WalkToPoint(model.aura, posed, start, p);
      ASSERT_TRUE(hit.found()) << p.transpose() << " from " << start;
      EXPECT_EQ(hit.tet, expected.tet);
      EXPECT_TRUE(hit.barycentric.isApprox(expected.barycentric, 1e-12));
    }
  }
  // Outside the cube: the walk leaves the mesh through a boundary face.
  EXPECT_FALSE(WalkToPoint(model.aura, posed, 0, V3(0.5, 0.5, 1.5)).found());
  // Zero steps: only the start tet is tried.
  const TetHit first = WalkToPoint(model.aura, posed, 0, points[0], 0);
  TetHit expected;
  LocateInPart(model.aura, posed, kPartPelvis, points[0], &expected);
  EXPECT_EQ(first.found(), expected.tet == 0);
}

}  // namespace
}  // namespace aura
