// Integration on the built-in average man (loaded from the suite's built cast): two of him
// facing each other 0.5 m apart, A's right hand posed onto B's left shoulder. Interaction
// points must exist on that hand in B's shoulder region; at 3 m there must be none.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <numbers>

#include "core/character/character_codec.h"
#include "core/collision/interaction_points.h"

namespace aura {
namespace {

using V3 = Eigen::Vector3d;
using Q = Eigen::Quaterniond;

const CharacterModel* SharedAverageMan() {
  static const CharacterModelPtr model = []() -> CharacterModelPtr {
    auto loaded = LoadCharacterModel(std::string(AURA_TEST_CAST_DIR) + "/average_man.aura");
    if (!loaded.ok()) {
      ADD_FAILURE() << loaded.status();
      return nullptr;
    }
    return *loaded;
  }();
  return model.get();
}

// B faces A (turned 180 degrees about Y) with its pelvis `distance_m` in front of A's.
Pose PartnerPose(const Skeleton& s, double distance_m) {
  Pose p = Pose::Rest(s);
  p.root_position.z() += distance_m;
  p.local_rotations[kPelvis] = Q(Eigen::AngleAxisd(std::numbers::pi, V3::UnitY()));
  return p;
}

// A's right arm swung forward and the elbow bent so that the right middle1 joint lands just
// above B's left shoulder joint (B's left is A's right side since B faces A): a small grid
// search over FK, no IK needed.
Pose HandOnShoulder(const Skeleton& s, const JointTransforms& partner) {
  const V3 target = partner.world_position[kLeftShoulder] + V3(0, 0.09, 0);
  Pose best = Pose::Rest(s), pose = best;
  double best_d = INFINITY;
  JointTransforms j;
  for (double yaw = 0; yaw <= 1.6; yaw += 0.05) {
    for (double lift = -0.6; lift <= 0.6; lift += 0.05) {
      for (double bend = 0; bend <= 1.6; bend += 0.1) {
        pose.local_rotations[kRightShoulder] =
            Q(Eigen::AngleAxisd(yaw, V3::UnitY())) * Q(Eigen::AngleAxisd(lift, V3::UnitZ()));
        pose.local_rotations[kRightElbow] = Q(Eigen::AngleAxisd(bend, V3::UnitY()));
        ForwardKinematics(s, pose, &j);
        const double d = (j.world_position[kRightMiddle1] - target).norm();
        if (d < best_d) best_d = d, best = pose;
      }
    }
  }
  std::printf("[collision] hand placed %.3f m from its target\n", best_d);
  return best;
}

TEST(CastIntegrationTest, HandOnPartnerShoulderAt05mAndNothingAt3m) {
  const CharacterModel* man = SharedAverageMan();
  if (!man) GTEST_SKIP() << "built-in template not available";
  const Skeleton& s = man->body.skeleton;
  const CollisionModelPtr collision = BuildCollisionModel(*man);
  PosedCharacter pa(collision), pb(collision);
  CollisionWorkspace ws;
  std::vector<InteractionPoint> points;

  PoseCharacter(*man, PartnerPose(s, 0.5), &pb);
  const Pose pose_a = HandOnShoulder(s, pb.joints);
  PoseCharacter(*man, pose_a, &pa);
  FindInteractionPoints(*man, &pa, *man, &pb, &ws, &points);

  int hand_on_shoulder = 0;
  for (const InteractionPoint& p : points) {
    if (p.skin_character != 0) continue;
    const int skin_part = man->aura.vertex_part[p.skin_vertex];
    const bool shoulder = p.part == kPartLeftUpperArm || p.part == kPartChest;
    hand_on_shoulder += skin_part == kPartRightHand && shoulder;
  }
  std::printf("[collision] %zu points (%d of A's right hand in B's shoulder region), pairs %d/%d\n",
              points.size(), hand_on_shoulder, ws.stats.part_pairs[0], ws.stats.part_pairs[1]);
  EXPECT_GT(hand_on_shoulder, 0);

  // Broad-phase loss (broad_phase.h): every skin vertex of A against every part of B's aura.
  int direction0 = 0, all_parts = 0;
  for (const InteractionPoint& p : points) direction0 += p.skin_character == 0;
  for (int v = 0; v < man->aura.num_skin_vertices; ++v) {
    all_parts += LocateInParts(man->aura, pb, 0xFFFF, pa.SkinVertex(v)).found();
  }
  std::printf("[collision] A's skin in B's aura: %d points with the broad phase, %d without\n",
              direction0, all_parts);
  EXPECT_LE(direction0, all_parts);

  // The real-size frame time (A and B posed, then both directions), printed only.
  using Clock = std::chrono::steady_clock;
  constexpr int kFrames = 20;
  const auto t0 = Clock::now();
  const Pose pose_b = PartnerPose(s, 0.5);
  for (int f = 0; f < kFrames; ++f) {
    PoseCharacter(*man, pose_a, &pa);
    PoseCharacter(*man, pose_b, &pb);
    FindInteractionPoints(*man, &pa, *man, &pb, &ws, &points);
  }
  const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count() / kFrames;
  std::printf(
      "[collision] average man x2 (%d aura verts, %d tets, %d skin verts): %.3f ms/frame "
      "(pose %.3f, broad %.4f, narrow %.3f, output %.3f ms in the last)\n",
      man->aura.NumVertices(), man->aura.NumTets(), man->aura.num_skin_vertices, ms,
      ws.stats.pose_s * 1e3, ws.stats.broad_phase_s * 1e3, ws.stats.narrow_phase_s * 1e3,
      ws.stats.output_s * 1e3);

  PoseCharacter(*man, PartnerPose(s, 3.0), &pb);
  FindInteractionPoints(*man, &pa, *man, &pb, &ws, &points);
  EXPECT_TRUE(points.empty()) << points.size();
  EXPECT_EQ(ws.stats.part_pairs[0] + ws.stats.part_pairs[1], 0);
}

// Lazy posing (posed_character.h): after PoseJoints, FindInteractionPoints poses only the
// parts it reads, and finds exactly the points of a fully posed pair; the rows it posed equal
// the full posing's, and PoseRemainder completes the rest.
TEST(CastIntegrationTest, LazyPosingFindsTheSamePointsAsPosingEverything) {
  const CharacterModel* man = SharedAverageMan();
  if (!man) GTEST_SKIP() << "built-in template not available";
  const Skeleton& s = man->body.skeleton;
  const CollisionModelPtr collision = BuildCollisionModel(*man);
  PosedCharacter full_a(collision), full_b(collision), lazy_a(collision), lazy_b(collision);
  CollisionWorkspace full_ws, lazy_ws;
  std::vector<InteractionPoint> full_points, lazy_points;

  const Pose pose_b = PartnerPose(s, 0.5);
  PoseCharacter(*man, pose_b, &full_b);
  const Pose pose_a = HandOnShoulder(s, full_b.joints);
  PoseCharacter(*man, pose_a, &full_a);
  FindInteractionPoints(*man, &full_a, *man, &full_b, &full_ws, &full_points);
  PoseJoints(*man, pose_a, &lazy_a);
  PoseJoints(*man, pose_b, &lazy_b);
  EXPECT_EQ(lazy_a.posed_parts, 0);
  EXPECT_FALSE(lazy_a.skin_posed);
  FindInteractionPoints(*man, &lazy_a, *man, &lazy_b, &lazy_ws, &lazy_points);

  ASSERT_GT(full_points.size(), 0u);
  ASSERT_EQ(lazy_points.size(), full_points.size());
  for (std::size_t i = 0; i < full_points.size(); ++i) {
    EXPECT_EQ(lazy_points[i].skin_character, full_points[i].skin_character);
    EXPECT_EQ(lazy_points[i].skin_vertex, full_points[i].skin_vertex);
    EXPECT_EQ(lazy_points[i].aura_tet, full_points[i].aura_tet);
    EXPECT_EQ(lazy_points[i].barycentric, full_points[i].barycentric);
  }
  // A hand on a shoulder needs a few of B's parts, not all 16.
  std::printf("[collision] lazy posing: %d of A's and %d of B's 16 parts posed\n",
              lazy_ws.stats.posed_parts[0], lazy_ws.stats.posed_parts[1]);
  EXPECT_LT(lazy_ws.stats.posed_parts[1], kNumBodyParts);
  for (const PosedCharacter* lazy : {&lazy_a, &lazy_b}) {
    const PosedCharacter& full = lazy == &lazy_a ? full_a : full_b;
    for (int p = 0; p < kNumBodyParts; ++p) {
      if (!(lazy->posed_parts & (1u << p))) continue;
      for (int v : collision->parts[p].aura_vertices) {
        ASSERT_EQ(lazy->aura_world.row(v), full.aura_world.row(v)) << "part " << p;
      }
      EXPECT_TRUE(lazy->part_trees[p].nodes()[0].box.isApprox(full.part_trees[p].nodes()[0].box));
    }
  }
  PoseRemainder(*man, &lazy_b);
  EXPECT_EQ(lazy_b.posed_parts, kAllParts);
  EXPECT_TRUE(lazy_b.skin_posed);
  EXPECT_EQ(lazy_b.aura_world, full_b.aura_world);
}

}  // namespace
}  // namespace aura
