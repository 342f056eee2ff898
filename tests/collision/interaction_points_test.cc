// Interaction points of two hand-built box characters (paper section 5): the point found, its
// tet, barycentric coordinates and eq. (10) weight; both directions; capacity; eq. (7).
#include "core/collision/interaction_points.h"

#include <gtest/gtest.h>

#include <numbers>

#include "core/geometry/tetrahedron.h"
#include "tests/collision/test_characters.h"

namespace aura {
namespace {

using testing_collision::MakeBoxCharacter;
using testing_collision::TestBox;
using V3 = Eigen::Vector3d;

// Box characters: a torso box (half 0.1 m, aura hat 0.1 m thick on y in [0.1, 0.2]) and a
// hand box at x = 1. Character B is A moved by `b_offset`.
struct TwoBoxes {
  CharacterModel model =
      MakeBoxCharacter({TestBox{}, TestBox{V3(1, 0, 0), 0.05, 0.05, kLeftWrist}});
  PosedCharacter pa{BuildCollisionModel(model)};
  PosedCharacter pb{BuildCollisionModel(model)};
  CollisionWorkspace ws;
  std::vector<InteractionPoint> points;

  explicit TwoBoxes(int max_points = kDefaultMaxInteractionPoints) : ws(max_points) {}
  void Run(const Pose& pose_a, const Pose& pose_b) {
    PoseCharacter(model, pose_a, &pa);
    PoseCharacter(model, pose_b, &pb);
    FindInteractionPoints(model, pa, model, pb, &ws, &points);
  }
  Pose At(const V3& root, const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity()) const {
    Pose p = Pose::Rest(model.body.skeleton);
    p.root_position = root;
    p.local_rotations[kPelvis] = q;
    return p;
  }
};

// B moved by (-0.15, -0.25, -0.15): its torso hat spans x, z in [-0.25, -0.05] and y in
// [-0.15, -0.05], so exactly one skin vertex of A, its corner 0 at (-0.1, -0.1, -0.1), lies
// inside, 0.05 m above B's skin: SD = 0.05, S = 0.5, w = (1 - 0.25) / 1.
TEST(InteractionPointsTest, VertexInsidePartnerAuraHasItsTetBarycentricsAndWeight) {
  TwoBoxes s;
  s.Run(s.At(V3::Zero()), s.At(V3(-0.15, -0.25, -0.15)));
  ASSERT_EQ(s.points.size(), 1u);
  const InteractionPoint& p = s.points[0];
  EXPECT_EQ(p.skin_character, 0);
  EXPECT_EQ(p.skin_vertex, 0);
  EXPECT_EQ(p.part, kPartPelvis);
  EXPECT_NEAR(p.weight, 0.75, 1e-12);
  // eq. (6): the barycentrics rebuild the skin vertex in B's posed tet.
  const V3 x = s.pa.SkinVertex(0);
  EXPECT_TRUE(x.isApprox(V3(-0.1, -0.1, -0.1), 1e-15));
  EXPECT_TRUE(TargetInteractionPoint(s.pb, s.model.aura, p).isApprox(x, 1e-14));
  EXPECT_NEAR(p.barycentric.sum(), 1, 1e-14);
  EXPECT_GE(p.barycentric.minCoeff(), -kInsideTolerance);
  // Hex coordinates (0.75, 0.5, 0.75) sit on the face x = z shared by two Kuhn tets (the ones
  // ordering z, x before y): the rule takes the lower index of the two.
  std::vector<int> holders;
  const auto& T = s.model.aura.T;
  for (int t = 0; t < s.model.aura.NumTets(); ++t) {
    const auto X = [&](int k) { return s.pb.aura_world.row(T(t, k)).transpose().eval(); };
    if (ContainsPoint(Barycentric(x, X(0), X(1), X(2), X(3)), kInsideTolerance))
      holders.push_back(t);
  }
  ASSERT_EQ(holders.size(), 2u);
  EXPECT_EQ(p.aura_tet, holders[0]);
  EXPECT_NEAR(p.barycentric.minCoeff(), 0, 1e-12);

  EXPECT_EQ(s.ws.stats.num_points, 1);
  EXPECT_EQ(s.ws.stats.dropped_points, 0);
  EXPECT_GT(s.ws.stats.part_pairs[0], 0);
}

TEST(InteractionPointsTest, BothDirectionsAndPerPartNormalisation) {
  TwoBoxes s;
  // B directly above A, its bottom face 0.04 m above A's top face (y = 0.1): B's four bottom
  // corners are inside A's hat at SD = 0.04 (S = 0.4), and A's top corners are below B's
  // skin, outside B's hat.
  s.Run(s.At(V3::Zero()), s.At(V3(0, 0.24, 0)));
  ASSERT_EQ(s.points.size(), 4u);
  for (const InteractionPoint& p : s.points) {
    EXPECT_EQ(p.skin_character, 1);
    EXPECT_EQ(p.part, kPartPelvis);
    EXPECT_NEAR(p.weight, (1 - 0.4 * 0.4) / 4, 1e-12);
    EXPECT_TRUE(TargetInteractionPoint(s.pa, s.model.aura, p)
                    .isApprox(s.pb.SkinVertex(p.skin_vertex), 1e-14));
  }
  // Vertex order within a direction: B's corners 0, 1, 4, 5 (y bit clear).
  EXPECT_EQ(s.points[0].skin_vertex, 0);
  EXPECT_EQ(s.points[3].skin_vertex, 5);

  // Swapping the arguments swaps the direction, not the points.
  FindInteractionPoints(s.model, s.pb, s.model, s.pa, &s.ws, &s.points);
  ASSERT_EQ(s.points.size(), 4u);
  EXPECT_EQ(s.points[0].skin_character, 0);
}

TEST(InteractionPointsTest, MovingThePartnerAwayRemovesAllPoints) {
  TwoBoxes s;
  s.Run(s.At(V3::Zero()), s.At(V3(0, 0.24, 0)));
  ASSERT_FALSE(s.points.empty());
  s.Run(s.At(V3::Zero()), s.At(V3(0, 3, 0)));
  EXPECT_TRUE(s.points.empty());
  EXPECT_EQ(s.ws.stats.part_pairs[0] + s.ws.stats.part_pairs[1], 0);
  EXPECT_EQ(s.ws.stats.candidate_vertices[0] + s.ws.stats.candidate_vertices[1], 0);
}

TEST(InteractionPointsTest, PointsPastTheCapacityAreDroppedAndCounted) {
  TwoBoxes s(/*max_points=*/3);
  s.Run(s.At(V3::Zero()), s.At(V3(0, 0.24, 0)));
  ASSERT_EQ(s.points.size(), 3u);
  EXPECT_EQ(s.ws.stats.dropped_points, 1);
  EXPECT_EQ(s.points.capacity(), 3u);
  for (const InteractionPoint& p : s.points) EXPECT_NEAR(p.weight, (1 - 0.16) / 3, 1e-12);
}

// Eq. (7): the target point has the same tet and barycentrics in the target's posed aura, so
// a rigid motion of the partner carries it rigidly.
TEST(InteractionPointsTest, RotatingThePartnerMovesTheTargetPointWithIt) {
  TwoBoxes s;
  const V3 root_b(0, 0.24, 0);
  s.Run(s.At(V3::Zero()), s.At(root_b));
  ASSERT_FALSE(s.points.empty());
  const std::vector<InteractionPoint> source = s.points;

  // The partner is A here (B's skin lies in A's aura): turn A by 60 degrees about Y and move it.
  const Eigen::Quaterniond q(Eigen::AngleAxisd(std::numbers::pi / 3, V3::UnitY()));
  const V3 moved_root(0.5, 0.1, -2);
  PosedCharacter target(BuildCollisionModel(s.model));
  PoseCharacter(s.model, s.At(moved_root, q), &target);
  for (const InteractionPoint& p : source) {
    const V3 before = TargetInteractionPoint(s.pa, s.model.aura, p);
    const V3 after = TargetInteractionPoint(target, s.model.aura, p);
    EXPECT_TRUE(after.isApprox(q * before + moved_root, 1e-12)) << p.skin_vertex;
  }

  // A differently shaped target of the same topology (every aura vertex scaled by 1.5 about
  // the root): same barycentrics in the scaled tet, i.e. the scaled point.
  CharacterModel bigger = s.model;
  bigger.aura.V *= 1.5;
  PosedCharacter big_posed(BuildCollisionModel(bigger));
  PoseCharacter(bigger, s.At(V3::Zero()), &big_posed);
  for (const InteractionPoint& p : source) {
    EXPECT_TRUE(TargetInteractionPoint(big_posed, bigger.aura, p)
                    .isApprox(1.5 * TargetInteractionPoint(s.pa, s.model.aura, p), 1e-12));
  }
}

}  // namespace
}  // namespace aura
