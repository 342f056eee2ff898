// PoseCharacter: the parallel LBS equals the reference SkinVertices, the skin is the aura's
// first rows, and the refitted per-part trees bound the posed tets. Also measures refit
// against rebuild on the largest synthetic aura.
#include "core/collision/posed_character.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "core/collision/narrow_phase.h"
#include "core/skinning/linear_blend.h"
#include "tests/collision/test_characters.h"

namespace aura {
namespace {

using testing_collision::MakeBoxCharacter;
using testing_collision::MakeSlabCharacter;
using testing_collision::TestBox;
using V3 = Eigen::Vector3d;

Pose TwistedPose(const Skeleton& skeleton) {
  Pose pose = Pose::Rest(skeleton);
  pose.root_position = V3(0.3, 0.9, -0.2);
  pose.local_rotations[kPelvis] = Eigen::AngleAxisd(0.7, V3(1, 2, 3).normalized());
  pose.local_rotations[kLeftShoulder] = Eigen::AngleAxisd(-0.4, V3::UnitZ());
  pose.local_rotations[kLeftWrist] = Eigen::AngleAxisd(1.1, V3::UnitX());
  return pose;
}

TEST(PosedCharacterTest, MatchesReferenceSkinningAndRefitsTheTrees) {
  const CharacterModel m =
      MakeBoxCharacter({TestBox{}, TestBox{V3(1, 0, 0), 0.05, 0.05, kLeftWrist}});
  PosedCharacter posed(BuildCollisionModel(m));
  const Pose pose = TwistedPose(m.body.skeleton);
  PoseCharacter(m, pose, &posed);

  Vertices expected;
  SkinVertices(m.aura.weights, posed.world_from_rest, m.aura.V, &expected);
  EXPECT_EQ(posed.aura_world, expected);  // same arithmetic, same order: bit-identical
  ASSERT_EQ(posed.skin_world().rows(), m.aura.num_skin_vertices);
  EXPECT_EQ(posed.skin_world(), expected.topRows(m.aura.num_skin_vertices));
  // Rigidly skinned to the wrist: the hand box moved with the wrist frame.
  const V3 rest = m.aura.V.row(8).transpose();
  const V3 world = posed.joints.world_rotation[kLeftWrist] *
                       (rest - m.body.skeleton.rest_positions.row(kLeftWrist).transpose()) +
                   posed.joints.world_position[kLeftWrist];
  EXPECT_TRUE(posed.SkinVertex(8).isApprox(world, 1e-14));

  for (int p = 0; p < kNumBodyParts; ++p) {
    const CollisionPart& part = posed.collision().parts[p];
    const AabbTree& tree = posed.part_trees[p];
    ASSERT_EQ(tree.empty(), part.tets.empty()) << p;
    // Every posed tet lies in its leaf's box (and so in every box above it).
    int tets_in_leaves = 0;
    for (const AabbTree::Node& node : tree.nodes()) {
      if (!node.is_leaf()) continue;
      for (int i = node.begin; i < node.begin + node.count; ++i, ++tets_in_leaves) {
        for (int c = 0; c < 4; ++c) {
          const V3 x = posed.aura_world.row(m.aura.T(part.tets[tree.items()[i]], c)).transpose();
          EXPECT_TRUE(node.box.contains(x));
          EXPECT_TRUE(tree.nodes()[0].box.contains(x));
        }
      }
    }
    EXPECT_EQ(tets_in_leaves, static_cast<int>(part.tets.size()));
  }
}

TEST(PosedCharacterTest, RefitVersusRebuild) {
  const CharacterModel m = MakeSlabCharacter(80, 3, 0.01);
  PosedCharacter posed(BuildCollisionModel(m));
  Pose pose = Pose::Rest(m.body.skeleton);
  pose.local_rotations[kPelvis] = Eigen::AngleAxisd(0.3, V3::UnitY());
  PoseCharacter(m, pose, &posed);
  AabbTree refitted = posed.part_trees[kPartPelvis];
  std::vector<Eigen::AlignedBox3d> boxes;  // the posed tets' boxes
  for (int t : posed.collision().parts[kPartPelvis].tets) {
    Eigen::AlignedBox3d box;
    for (int c = 0; c < 4; ++c) box.extend(posed.aura_world.row(m.aura.T(t, c)).transpose());
    boxes.push_back(box);
  }

  using Clock = std::chrono::steady_clock;
  constexpr int kRuns = 20;
  const auto t0 = Clock::now();
  for (int r = 0; r < kRuns; ++r) refitted.Refit(boxes);
  const auto t1 = Clock::now();
  AabbTree rebuilt;
  for (int r = 0; r < kRuns; ++r) rebuilt = AabbTree(boxes);
  const auto t2 = Clock::now();
  const double refit_ms = std::chrono::duration<double, std::milli>(t1 - t0).count() / kRuns;
  const double build_ms = std::chrono::duration<double, std::milli>(t2 - t1).count() / kRuns;
  std::printf("[collision] %zu tets: refit %.3f ms, rebuild %.3f ms (x%.1f)\n", boxes.size(),
              refit_ms, build_ms, build_ms / refit_ms);

  // Under a rigid motion of the part the refitted tree prunes as well as a fresh one: both
  // find the same tets, and the root boxes agree.
  EXPECT_TRUE(refitted.nodes()[0].box.isApprox(rebuilt.nodes()[0].box, 1e-14));
  for (int i = 0; i < 50; ++i) {
    const V3 p = posed.aura_world.row(37 * i + 5).transpose() + V3(0.001, 0.0015, 0.0007);
    std::vector<int> a, b;
    const Eigen::AlignedBox3d q(p, p);
    refitted.ForEachOverlapping(q, [&](int k) { a.push_back(k); });
    rebuilt.ForEachOverlapping(q, [&](int k) { b.push_back(k); });
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    EXPECT_EQ(a, b);
  }
}

}  // namespace
}  // namespace aura
