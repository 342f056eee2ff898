#include "core/aura/body_parts.h"

#include <gtest/gtest.h>

#include <set>

#include "core/aura/pose_sampler.h"
#include "core/skeleton/joints.h"
#include "core/skinning/linear_blend.h"
#include "tests/aura/test_shapes.h"

namespace aura {
namespace {

TEST(BodyParts, EveryJointHasAPartAndEveryPartItsBone) {
  std::set<int> parts;
  for (int j = 0; j < kNumJoints; ++j) {
    const int p = PartOfJoint(j);
    ASSERT_GE(p, 0);
    ASSERT_LT(p, kNumBodyParts);
    parts.insert(p);
    // Mirrored joints land in mirrored parts (left/right parts are adjacent: even/odd).
    const int m = PartOfJoint(MirrorJoint(j));
    const int expected = p < kPartLeftUpperArm ? p : (p % 2 == 0 ? p + 1 : p - 1);
    EXPECT_EQ(m, expected) << j;
  }
  EXPECT_EQ(parts.size(), static_cast<size_t>(kNumBodyParts));
  for (int p = 0; p < kNumBodyParts; ++p) {
    EXPECT_EQ(PartOfJoint(BoneOfPart(p).joint), p);
    EXPECT_EQ(kJointParents[BoneOfPart(p).child], BoneOfPart(p).joint);
  }
  EXPECT_EQ(PartOfJoint(kLeftThumb3), kPartLeftHand);
  EXPECT_EQ(PartOfJoint(kRightCollar), kPartChest);
}

TEST(BodyParts, TetPartIsTheMajorityAndTiesGoToTheFirstVertex) {
  Tetrahedra T(3, 4);
  T << 0, 1, 2, 3,  //
      1, 0, 2, 4,   //
      1, 3, 2, 5;
  const std::vector<uint8_t> vp = {2, 5, 5, 7, 5, 7};
  const std::vector<uint8_t> tp = TetParts(T, vp);
  EXPECT_EQ(tp[0], 5);  // 5, 5 beat 2, 7
  EXPECT_EQ(tp[1], 5);  // three of four
  EXPECT_EQ(tp[2], 5);  // 5, 7, 5, 7: a tie, the first vertex's part
}

TEST(PoseSampler, DeterministicAndWithinTheLimits) {
  const Skeleton sk = testing::TPoseSkeleton();
  const auto a = SamplePlausiblePoses(sk, 50, 7), b = SamplePlausiblePoses(sk, 50, 7);
  const auto c = SamplePlausiblePoses(sk, 50, 8);
  for (int i = 0; i < 50; ++i)
    for (int j = 0; j < kNumJoints; ++j) {
      EXPECT_TRUE(a[i].local_rotations[j].coeffs() == b[i].local_rotations[j].coeffs());
      const JointLimit l = PlausibleLimit(j);
      const double angle = Eigen::AngleAxisd(a[i].local_rotations[j]).angle() * 180 / M_PI;
      const double bound = l.kind == JointLimit::Kind::kHinge ? l.max_deg
                           : l.kind == JointLimit::Kind::kCone ? l.max_swing_deg + l.max_twist_deg
                                                                : 0.0;
      EXPECT_LE(angle, bound + 1e-6) << j;
    }
  EXPECT_FALSE(a[0].local_rotations[kLeftElbow].coeffs() ==
               c[0].local_rotations[kLeftElbow].coeffs());
  // Elbows flex forward: the posed wrist moves toward +Z of the upper arm.
  JointTransforms jt;
  for (const Pose& p : a) {
    ForwardKinematics(sk, p, &jt);
    const Eigen::Vector3d local =
        jt.world_rotation[kLeftShoulder].transpose() *
        (jt.world_position[kLeftWrist] - jt.world_position[kLeftShoulder]);
    EXPECT_GE(local.z(), -0.02);
  }
}

// A stick figure: for every bone a ring of "skin" points 4 cm and "aura" points 14 cm
// around the bone segment, rigidly weighted to the bone's joint, blended 50/50 with the parent
// at the bone's first end.
AuraMesh StickFigure(const Skeleton& sk) {
  std::vector<Eigen::Vector3d> skin, air;
  std::vector<std::pair<int, int>> skin_j, air_j;  // (joint, parent joint or -1)
  for (int c = 1; c < kNumJoints; ++c) {
    const int j = kJointParents[c];
    const Eigen::Vector3d a = sk.rest_positions.row(j), b = sk.rest_positions.row(c);
    const Eigen::Vector3d d = (b - a).normalized();
    const Eigen::Vector3d u = d.cross(std::abs(d.y()) < 0.9 ? Eigen::Vector3d::UnitY()
                                                            : Eigen::Vector3d::UnitX()).normalized();
    const Eigen::Vector3d w = d.cross(u);
    for (int s = 0; s <= 4; ++s)
      for (int k = 0; k < 8; ++k) {
        const double phi = 2 * M_PI * k / 8;
        const Eigen::Vector3d p = a + (b - a) * s / 4.0, r = std::cos(phi) * u + std::sin(phi) * w;
        const int blend = s == 0 ? kJointParents[j] : -1;
        skin.push_back(p + 0.04 * r), skin_j.push_back({j, blend});
        air.push_back(p + 0.14 * r), air_j.push_back({j, blend});
      }
  }
  AuraMesh m;
  m.num_skin_vertices = static_cast<int>(skin.size());
  const int n = static_cast<int>(skin.size() + air.size());
  m.V.resize(n, 3);
  m.weights.Resize(n);
  for (int v = 0; v < n; ++v) {
    const bool is_skin = v < m.num_skin_vertices;
    const int i = is_skin ? v : v - m.num_skin_vertices;
    m.V.row(v) = (is_skin ? skin[i] : air[i]).transpose();
    const auto [j, p] = is_skin ? skin_j[i] : air_j[i];
    if (p >= 0) m.weights.joints.row(v) << j, p, 0, 0, m.weights.weights.row(v) << 0.5, 0.5, 0, 0;
    else m.weights.joints(v, 0) = j, m.weights.weights(v, 0) = 1;
  }
  m.vertex_part = VertexParts(m.weights);
  return m;
}

TEST(PartCylinders, HoldTheSkinAndAuraInPosesNotUsedToBuildThem) {
  const Skeleton sk = testing::TPoseSkeleton();
  const AuraMesh fig = StickFigure(sk);
  const PartCylinders cyl = ComputePartCylinders(sk, fig, SamplePlausiblePoses(sk, 300, 1));
  JointTransforms jt;
  SkinningTransforms m;
  Vertices x;
  int outside_inner = 0, outside_outer = 0;
  for (const Pose& pose : SamplePlausiblePoses(sk, 100, 2)) {
    ForwardKinematics(sk, pose, &jt);
    ComputeSkinningTransforms(sk, jt, &m);
    SkinVertices(fig.weights, m, fig.V, &x);
    for (int v = 0; v < x.rows(); ++v) {
      const int p = fig.vertex_part[v];
      if (v < fig.num_skin_vertices) outside_inner += !cyl.inner[p].Contains(x.row(v), jt);
      outside_outer += !cyl.outer[p].Contains(x.row(v), jt);
    }
  }
  EXPECT_EQ(outside_inner, 0);
  EXPECT_EQ(outside_outer, 0);
  // And they are not absurdly large: the forearm's outer radius is about 0.14 m + margin.
  EXPECT_LT(cyl.outer[kPartLeftForearm].radius_m, 0.25);
  EXPECT_GT(cyl.outer[kPartLeftForearm].radius_m, 0.14);
  EXPECT_LT(cyl.inner[kPartLeftForearm].radius_m, cyl.outer[kPartLeftForearm].radius_m);
}

}  // namespace
}  // namespace aura
