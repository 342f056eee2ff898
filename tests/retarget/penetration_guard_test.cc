#include "core/retarget/penetration_guard.h"

#include <gtest/gtest.h>

#include "core/aura/skin_face_tets.h"
#include "core/geometry/tetrahedron.h"
#include "core/skinning/linear_blend.h"
#include "tests/common/heap_counter.h"
#include "tests/retarget/cast_fixture.h"

namespace aura {
namespace {

using testing_retarget::Character;

// Known answers on a real aura: each skin face is a face of its tet, a point on it is that
// point of the tet, and lifting it by h puts it where the aura's rest distance (linear over
// the tet) is h.
TEST(SkinFaceTets, EverySkinFaceNamesItsTetAndLiftsByTheRestDistance) {
  const RuntimeCharacter c = Character("heavy");
  const AuraMesh& aura = c.model->aura;
  const TriMesh& skin = c.model->body.skin;
  const std::vector<SkinFaceTet>& faces = c.collision->skin_face_tets;
  ASSERT_EQ(static_cast<int>(faces.size()), skin.F.rows());
  const Eigen::Vector3d face_bary(0.2, 0.5, 0.3);
  for (int f = 0; f < skin.F.rows(); f += 7) {
    const SkinFaceTet& ft = faces[f];
    ASSERT_GE(ft.tet, 0);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(aura.T(ft.tet, ft.corner[k]), skin.F(f, k));
    EXPECT_GE(aura.T(ft.tet, ft.apex), aura.num_skin_vertices) << "apex off the skin";

    const AuraPoint on = AuraPointOnSkinFace(aura, ft, face_bary, 0.0);
    Eigen::Vector3d tet_point = Eigen::Vector3d::Zero(), face_point = Eigen::Vector3d::Zero();
    for (int k = 0; k < 4; ++k)
      tet_point += on.barycentric[k] * aura.V.row(aura.T(ft.tet, k)).transpose();
    for (int k = 0; k < 3; ++k) face_point += face_bary[k] * skin.V.row(skin.F(f, k)).transpose();
    EXPECT_LT((tet_point - face_point).norm(), 1e-12);

    const double lift = 0.002;
    const AuraPoint lifted = AuraPointOnSkinFace(aura, ft, face_bary, lift);
    EXPECT_NEAR(lifted.barycentric.sum(), 1.0, 1e-12);
    double rest_distance = 0;
    for (int k = 0; k < 4; ++k) {
      rest_distance += lifted.barycentric[k] * aura.rest_signed_distance[aura.T(ft.tet, k)];
    }
    // The lift is at most 0.9 of the apex's distance (the point stays inside the tet).
    const double apex_distance = aura.rest_signed_distance[aura.T(ft.tet, ft.apex)];
    EXPECT_NEAR(rest_distance, std::min(lift, 0.9 * apex_distance), 1e-12) << "face " << f;
  }
}

std::array<SkinningTransforms, 2> TransformsOf(const std::array<RuntimeCharacter, 2>& c,
                                               const std::array<Pose, 2>& poses) {
  std::array<SkinningTransforms, 2> out;
  for (int i = 0; i < 2; ++i) {
    JointTransforms joints;
    ForwardKinematics(c[i].model->body.skeleton, poses[i], &joints);
    ComputeSkinningTransforms(c[i].model->body.skeleton, joints, &out[i]);
  }
  return out;
}

// Two rest bodies facing each other, overlapping by a few centimetres: the guard names
// exactly the skin vertices that an independent test (winding number) finds inside the
// partner, and each constraint's point lies just outside the partner.
TEST(PenetrationGuard, FindsTheVerticesInsideThePartnerAndPointsJustOutsideIt) {
  const std::array<RuntimeCharacter, 2> c = {Character("average_man"), Character("heavy")};
  SessionOptions options;
  options.guard_max_per_target = 4096;  // every one, to compare with the independent test
  PenetrationGuard guard(c, options);
  std::vector<ik::InteractionConstraint> constraints;

  std::array<Pose, 2> apart = {Pose::Rest(c[0].model->body.skeleton),
                               Pose::Rest(c[1].model->body.skeleton)};
  apart[1].root_position.z() += 1.0;
  apart[1].local_rotations[kPelvis] = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitY());
  EXPECT_EQ(guard.Find(TransformsOf(c, apart), 1.0, &constraints), 0);
  EXPECT_TRUE(constraints.empty());

  // Chest to belly: the heavy character's front is ~0.15 m ahead of its pelvis, the man's ~0.12.
  std::array<Pose, 2> overlapping = apart;
  overlapping[1].root_position.z() = 0.23;
  const auto transforms = TransformsOf(c, overlapping);
  const int found = guard.Find(transforms, 0.5, &constraints);
  ASSERT_GT(found, 10);
  ASSERT_EQ(static_cast<int>(constraints.size()), found);
  EXPECT_GT(guard.max_depth_m(), 0.01);

  std::array<Vertices, 2> skin;
  std::array<std::unique_ptr<TriangleTree>, 2> tree;
  for (int i = 0; i < 2; ++i) {
    SkinVertices(c[i].model->body.weights, transforms[i], c[i].model->body.skin.V, &skin[i]);
    tree[i] = std::make_unique<TriangleTree>(c[i].model->body.skin);
    tree[i]->Refit(skin[i]);
  }
  std::array<int, 2> per_target{};
  int near_surface = 0;
  for (const ik::InteractionConstraint& k : constraints) {
    const int partner = 1 - k.character;
    ++per_target[k.character];
    EXPECT_EQ(k.weight, 0.5);
    const Eigen::Vector3d x = skin[k.character].row(k.skin_vertex).transpose();
    EXPECT_GT(tree[partner]->WindingNumber(x), 0.5) << "vertex " << k.skin_vertex << " is outside";
    EXPECT_LT(tree[partner]->SignedDistance(x), -options.penetration_tolerance_m);
    // The constraint's point, in the partner's posed aura (eq. 7), is just off its skin.
    const AuraMesh& aura = c[partner].model->aura;
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (int j = 0; j < 4; ++j) {
      p += k.barycentric[j] *
           SkinVertex(aura.weights, transforms[partner], aura.V, aura.T(k.partner_tet, j));
    }
    ClosestPointResult closest;
    const double d = tree[partner]->SignedDistance(p, TriangleTree::kNoBound, &closest);
    EXPECT_GT(d, 0.0);
    EXPECT_LT(d, 0.02);
    near_surface += d < 0.005;
    // One-sided along the partner's outward normal there: the vertex is below its point.
    ASSERT_TRUE(k.one_sided());
    EXPECT_NEAR(k.normal.norm(), 1.0, 1e-9);
    EXPECT_GT(k.normal.dot(tree[partner]->FaceNormal(closest.face)), 0.5);
    EXPECT_LT(k.normal.dot(x - p), 0.0);
  }
  // Posing moves a point lifted 2 mm at rest by a little more or less (the tet's apex has aura
  // weights of its own), not by centimetres.
  EXPECT_GE(near_surface, 0.95 * found);
  EXPECT_GT(per_target[0], 0);
  EXPECT_GT(per_target[1], 0);
  // And nothing deeper is missed.
  for (int i = 0; i < 2; ++i) {
    int missed = 0, inside = 0;
    for (int v = 0; v < skin[i].rows(); ++v) {
      const Eigen::Vector3d x = skin[i].row(v).transpose();
      if (tree[1 - i]->SignedDistanceOfPosedSkin(x, TriangleTree::kNoBound, nullptr) > -0.005)
        continue;
      ++inside;
      bool named = false;
      for (const ik::InteractionConstraint& k : constraints)
        named |= k.character == i && k.skin_vertex == v;
      missed += !named;
    }
    EXPECT_GT(inside, 0);
    EXPECT_EQ(missed, 0) << "target " << i << ": " << missed << " of " << inside << " missed";
  }
}

// The guard runs on the per-frame path of a batch session: after the first frame it allocates
// nothing.
TEST(PenetrationGuard, SteadyStateFramesAllocateNothing) {
  const std::array<RuntimeCharacter, 2> c = {Character("average_man"), Character("heavy")};
  PenetrationGuard guard(c, SessionOptions{});
  std::vector<ik::InteractionConstraint> constraints;
  constraints.reserve(2 * SessionOptions{}.guard_max_per_target);
  std::array<Pose, 2> poses = {Pose::Rest(c[0].model->body.skeleton),
                               Pose::Rest(c[1].model->body.skeleton)};
  poses[1].local_rotations[kPelvis] = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitY());
  std::vector<std::array<SkinningTransforms, 2>> transforms;
  for (int f = 0; f < 8; ++f) {
    poses[1].root_position.z() = 0.23 + 0.005 * f;
    transforms.push_back(TransformsOf(c, poses));
  }
  const auto frame = [&](int f) {
    constraints.clear();
    return guard.Find(transforms[f], 1.0, &constraints);
  };
  ASSERT_GT(frame(0), 10);
  frame(1);
  int found = 0;
  const testing_heap::AllocationCounter allocations;
  for (int f = 2; f < 8; ++f) found += frame(f);
  EXPECT_EQ(allocations.count(), 0);
  EXPECT_GT(found, 0);
}

}  // namespace
}  // namespace aura
