// Interaction points of two hand-built box characters (paper section 5): the point found, its
// tet, barycentric coordinates and eq. (10) weight; both directions; capacity; eq. (7).
#include "core/collision/interaction_points.h"

#include <gtest/gtest.h>

#include <algorithm>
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

  explicit TwoBoxes(int max_points = kDefaultMaxInteractionPoints,
                    InteractionFalloff falloff = InteractionFalloff::kPaper)
      : ws(max_points, /*temporal_coherence=*/true, falloff) {}
  void Run(const Pose& pose_a, const Pose& pose_b) {
    PoseCharacter(model, pose_a, &pa);
    PoseCharacter(model, pose_b, &pb);
    FindInteractionPoints(model, &pa, model, &pb, &ws, &points);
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
// inside, 0.05 m above B's skin: SD = 0.05, S = 0.5, w = (1 - 0.25) / 1 (the paper's
// profile; (1 - 0.5)^4 with kContact).
TEST(InteractionPointsTest, VertexInsidePartnerAuraHasItsTetBarycentricsAndWeight) {
  TwoBoxes contact(kDefaultMaxInteractionPoints, InteractionFalloff::kContact);
  contact.Run(contact.At(V3::Zero()), contact.At(V3(-0.15, -0.25, -0.15)));
  ASSERT_EQ(contact.points.size(), 1u);
  EXPECT_NEAR(contact.points[0].weight, 0.0625, 1e-12);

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
  FindInteractionPoints(s.model, &s.pb, s.model, &s.pa, &s.ws, &s.points);
  ASSERT_EQ(s.points.size(), 4u);
  EXPECT_EQ(s.points[0].skin_character, 0);
}

TEST(InteractionPointsTest, FalloffProfilesKnownValues) {
  for (double s : {0.0, 0.25, 0.5, 1.0}) {
    EXPECT_DOUBLE_EQ(InteractionFalloffWeight(InteractionFalloff::kPaper, s), 1 - s * s);
    EXPECT_DOUBLE_EQ(InteractionFalloffWeight(InteractionFalloff::kContact, s),
                     (1 - s) * (1 - s) * (1 - s) * (1 - s));
  }
  for (InteractionFalloff f : {InteractionFalloff::kPaper, InteractionFalloff::kContact}) {
    InteractionFalloff parsed =
        f == InteractionFalloff::kPaper ? InteractionFalloff::kContact : InteractionFalloff::kPaper;
    ASSERT_TRUE(ParseInteractionFalloff(InteractionFalloffName(f), &parsed));
    EXPECT_EQ(parsed, f);
  }
  InteractionFalloff unchanged = InteractionFalloff::kContact;
  EXPECT_FALSE(ParseInteractionFalloff("steep", &unchanged));
  EXPECT_EQ(unchanged, InteractionFalloff::kContact);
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

// Temporal coherence (narrow_phase.h) changes the cost, not the answer: over a sliding
// contact, the walks from last frame's tets find exactly the vertices that locating from
// scratch finds, each in a tet that holds it; Reset makes the next frame start from scratch.
TEST(InteractionPointsTest, WalkingFromThePreviousTetsFindsTheSamePoints) {
  const CharacterModel slab = testing_collision::MakeSlabCharacter(12, 3, 0.02);
  const QuerySpacing every_vertex{0, 0};
  PosedCharacter pa(BuildCollisionModel(slab, every_vertex));
  PosedCharacter pb(BuildCollisionModel(slab, every_vertex));
  CollisionWorkspace coherent, scratch(kDefaultMaxInteractionPoints, /*temporal_coherence=*/false);
  std::vector<InteractionPoint> walked_points, scratch_points;
  int walked = 0;
  for (int f = 0; f < 20; ++f) {
    Pose a = Pose::Rest(slab.body.skeleton), b = a;
    // B is A turned over, its sheet inside A's aura, sliding 3 mm a frame (a sixth of a tet)
    // and sinking slowly so that vertices move between tets and layers.
    b.local_rotations[kPelvis] = Eigen::AngleAxisd(std::numbers::pi, V3::UnitX());
    b.root_position = V3(0.003 * f + 0.0071, 0.05 - 0.001 * f, 12 * 0.02 + 0.0043);
    PoseCharacter(slab, a, &pa);
    PoseCharacter(slab, b, &pb);
    FindInteractionPoints(slab, &pa, slab, &pb, &coherent, &walked_points);
    FindInteractionPoints(slab, &pa, slab, &pb, &scratch, &scratch_points);
    ASSERT_EQ(walked_points.size(), scratch_points.size()) << "frame " << f;
    ASSERT_GT(walked_points.size(), 100u);
    for (std::size_t i = 0; i < walked_points.size(); ++i) {
      const InteractionPoint& p = walked_points[i];
      ASSERT_EQ(p.skin_character, scratch_points[i].skin_character);
      ASSERT_EQ(p.skin_vertex, scratch_points[i].skin_vertex);
      const PosedCharacter& skin = p.skin_character == 0 ? pa : pb;
      const PosedCharacter& partner = p.skin_character == 0 ? pb : pa;
      EXPECT_GE(p.barycentric.minCoeff(), -kInsideTolerance);
      EXPECT_TRUE(TargetInteractionPoint(partner, slab.aura, p)
                      .isApprox(skin.SkinVertex(p.skin_vertex), 1e-12));
    }
    if (f == 0) {
      EXPECT_EQ(coherent.stats.walked_points, 0);  // nothing to walk from yet
    }
    walked += coherent.stats.walked_points;
    EXPECT_EQ(scratch.stats.walked_points, 0);
  }
  EXPECT_GT(walked, 19 * 100);  // most points were found by walking
  coherent.Reset();
  FindInteractionPoints(slab, &pa, slab, &pb, &coherent, &walked_points);
  EXPECT_EQ(coherent.stats.walked_points, 0);
  EXPECT_EQ(walked_points.size(), scratch_points.size());
}

// The query subset (collision_model.h): a Poisson-disk sample whose kept vertices are at least
// the spacing apart, and which covers every dropped vertex within the spacing.
TEST(InteractionPointsTest, QueryVerticesAreAnEvenlySpacedCover) {
  const CharacterModel slab = testing_collision::MakeSlabCharacter(30, 1, 0.01);
  std::vector<int> all(static_cast<std::size_t>(slab.aura.num_skin_vertices));
  for (int v = 0; v < slab.aura.num_skin_vertices; ++v) all[v] = v;
  const std::vector<int> kept = PoissonDiskSubset(slab.aura.V, all, 0.03);
  EXPECT_EQ(PoissonDiskSubset(slab.aura.V, all, 0), all);
  ASSERT_TRUE(std::is_sorted(kept.begin(), kept.end()));
  // A 31 x 31 sheet at 1 cm: every third row and column is one valid greedy answer (121),
  // and no 3 cm packing of a 30 cm square holds more than about 2 / sqrt(3) of that.
  EXPECT_GE(kept.size(), 100u);
  EXPECT_LE(kept.size(), 150u);
  const auto dist = [&](int u, int v) { return (slab.aura.V.row(u) - slab.aura.V.row(v)).norm(); };
  for (std::size_t i = 0; i < kept.size(); ++i) {
    for (std::size_t j = i + 1; j < kept.size(); ++j) EXPECT_GE(dist(kept[i], kept[j]), 0.03 - 1e-12);
  }
  for (int v : all) {
    double nearest = 1e9;
    for (int u : kept) nearest = std::min(nearest, dist(u, v));
    EXPECT_LT(nearest, 0.03) << v;
  }
  // The model's default keeps such a subset per part; the test characters' parts hold them.
  const CollisionModelPtr model = BuildCollisionModel(slab);
  EXPECT_EQ(model->query_vertices->parts[kPartPelvis], kept);
  // A session at the model's spacing shares its subset; at another it gets its own.
  EXPECT_EQ(QueryVerticesFor(slab, *model, QuerySpacing{}), model->query_vertices);
  EXPECT_EQ(QueryVerticesFor(slab, *model, QuerySpacing{0, 0})->parts[kPartPelvis],
            model->parts[kPartPelvis].skin_vertices);
}

}  // namespace
}  // namespace aura
