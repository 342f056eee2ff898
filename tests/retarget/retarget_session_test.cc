#include "core/retarget/retarget_session.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "tests/retarget/cast_fixture.h"

namespace aura {
namespace {

using testing_retarget::Character;
using testing_retarget::FacingPair;

struct RunFigures {
  double mean_error_m = 0;
  int points = 0;
  int converged = 0;
  int frames = 0;
};

RunFigures RunMethod(RetargetMethod method, const std::string& target_a, const std::string& target_b,
               int frames) {
  const RuntimeCharacter sa = Character("average_man"), sb = Character("average_woman");
  SessionOptions options;
  options.method = method;
  options.measure_interaction_error = true;
  auto session = RetargetSession::Create({sa, sb}, {Character(target_a), Character(target_b)},
                                         options);
  EXPECT_TRUE(session.ok()) << session.status();
  RunFigures figures;
  if (!session.ok()) return figures;
  double error_sum = 0;
  for (int f = 0; f < frames; ++f) {
    const FrameResult& r = (*session)->Process(
        FacingPair(sa.model->body.skeleton, sb.model->body.skeleton, 0.45, f));
    figures.points += r.interaction_points;
    figures.converged += r.ik.converged;
    for (double e : (*session)->point_errors_m()) error_sum += e;
    for (const Pose& p : r.target) {
      EXPECT_TRUE(p.root_position.allFinite());
      for (const auto& q : p.local_rotations) EXPECT_NEAR(q.norm(), 1.0, 1e-9);
    }
  }
  figures.frames = frames;
  figures.mean_error_m = figures.points ? error_sum / figures.points : 0;
  return figures;
}

TEST(RetargetSession, CloseFacingPairInteractsAndTheAuraMethodKeepsTheInteraction) {
  const RunFigures aura = RunMethod(RetargetMethod::kAura, "tall", "heavy", 8);
  const RunFigures no_spatial = RunMethod(RetargetMethod::kNoSpatial, "tall", "heavy", 8);
  const RunFigures naive = RunMethod(RetargetMethod::kNaive, "tall", "heavy", 8);
  // The same source motion gives the same interaction points whatever the method.
  EXPECT_GT(aura.points, 100);
  EXPECT_EQ(aura.points, no_spatial.points);
  EXPECT_EQ(aura.points, naive.points);
  // Es pulls the targets' skin onto the corresponding aura points; without it they drift.
  EXPECT_LT(aura.mean_error_m, 0.6 * no_spatial.mean_error_m)
      << "aura " << aura.mean_error_m << " m, no-spatial " << no_spatial.mean_error_m << " m";
  EXPECT_LT(aura.mean_error_m, naive.mean_error_m);
  EXPECT_GE(aura.converged, aura.frames / 2);
}

TEST(RetargetSession, SameCharactersAsSourceAndTargetReproduceTheSource) {
  const RuntimeCharacter a = Character("average_man"), b = Character("average_woman");
  SessionOptions options;
  options.measure_interaction_error = true;
  auto session = RetargetSession::Create({a, b}, {a, b}, options);
  ASSERT_TRUE(session.ok()) << session.status();
  for (int f = 0; f < 4; ++f) {
    const auto source = FacingPair(a.model->body.skeleton, b.model->body.skeleton, 0.45, f);
    const FrameResult& r = (*session)->Process(source);
    for (int i = 0; i < 2; ++i) {
      EXPECT_LT((r.target[i].root_position - source[i].root_position).norm(), 0.01);
    }
    for (double e : (*session)->point_errors_m()) EXPECT_LT(e, 0.01);
  }
}

// The query spacing is the session's (collision_model.h): on the same characters, a session at
// the default spacing locates only the collision models' precomputed subset, and one that
// locates every skin vertex finds more points.
TEST(RetargetSession, QuerySpacingIsChosenPerSession) {
  const RuntimeCharacter a = Character("average_man"), b = Character("average_woman");
  SessionOptions every_vertex;
  every_vertex.query_spacing = {0, 0};
  auto subset = RetargetSession::Create({a, b}, {a, b}, SessionOptions{});
  auto all = RetargetSession::Create({a, b}, {a, b}, every_vertex);
  ASSERT_TRUE(subset.ok() && all.ok());
  const auto source = FacingPair(a.model->body.skeleton, b.model->body.skeleton, 0.45, 0);
  const int n_subset = (*subset)->Process(source).interaction_points;
  const int n_all = (*all)->Process(source).interaction_points;
  EXPECT_GT(n_subset, 0);
  EXPECT_GT(n_all, n_subset);
  const std::array<const RuntimeCharacter*, 2> owner = {&a, &b};
  for (const InteractionPoint& p : (*subset)->points()) {
    const RuntimeCharacter& c = *owner[p.skin_character];
    const std::vector<int>& kept =
        c.collision->query_vertices->parts[c.model->aura.vertex_part[p.skin_vertex]];
    EXPECT_TRUE(std::binary_search(kept.begin(), kept.end(), p.skin_vertex)) << p.skin_vertex;
  }
}

TEST(RetargetSession, RefusesBadOptionsAndCharactersOfAnotherTopology) {
  const RuntimeCharacter a = Character("average_man"), b = Character("average_woman");
  SessionOptions bad;
  bad.weights.interaction = -1;
  auto s = RetargetSession::Create({a, b}, {a, b}, bad);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.status().message().find("weights.interaction"), std::string::npos);

  auto other = std::make_shared<CharacterModel>(*a.model);
  other->aura.T.conservativeResize(other->aura.T.rows() - 1, 4);
  other->aura.tet_part.pop_back();
  auto mismatch = RetargetSession::Create({a, b}, {MakeRuntimeCharacter(other), b}, {});
  ASSERT_FALSE(mismatch.ok());
  EXPECT_EQ(mismatch.status().code(), absl::StatusCode::kFailedPrecondition);
}

}  // namespace
}  // namespace aura
