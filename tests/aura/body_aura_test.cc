// Integration: the template aura of the built-in template body, fitted to every character of
// the built-in cast (paper section 4), with the correspondence check of paper eq. (7).
#include <gtest/gtest.h>

#include <cmath>

#include "core/aura/body_parts.h"
#include "core/aura/crease_layer.h"
#include "core/geometry/tetrahedron.h"
#include "core/skeleton/joints.h"
#include "tests/aura/body_aura_fixture.h"

namespace aura {
namespace {

using testing::SharedBodyAura;

int ClosestSkinVertex(const Vertices& V, int ns, const Eigen::Vector3d& p) {
  int best = 0;
  for (int v = 1; v < ns; ++v)
    if ((V.row(v).transpose() - p).squaredNorm() < (V.row(best).transpose() - p).squaredNorm())
      best = v;
  return best;
}

int DominantJoint(const SkinWeights& w, int v) {
  int best = 0;
  for (int k = 1; k < SkinWeights::kMaxInfluences; ++k)
    if (w.weights(v, k) > w.weights(v, best)) best = k;
  return w.joints(v, best);
}

// The build time is printed (aura-bench build measures it), not asserted.
TEST(BodyAura, TemplateMeetsTheSizeAndQualityTargets) {
  const auto& f = SharedBodyAura();
  ASSERT_EQ(f.error, "");
  const AuraOptions defaults;
  EXPECT_EQ(ValidateAuraMesh(f.aura, f.model->Template().skin, defaults.min_tet_volume_m3), "");
  EXPECT_GE(f.aura.NumTets(), 15000);
  EXPECT_LE(f.aura.NumTets(), 35000);
  EXPECT_GT(f.report.quality.min_dihedral_deg, defaults.min_dihedral_deg);
  std::printf("template aura: %d tets in %.2f s\n", static_cast<int>(f.aura.NumTets()), f.report.seconds_total);
  EXPECT_EQ(ValidateSkinWeights(f.aura.weights), "");
  // The body has creases where TetGen alone bridges the skin with all-skin tets; none is
  // left at the end, so every tet has a vertex the fit can move.
  EXPECT_GT(f.report.all_skin_tets_initial, 0);
  EXPECT_EQ(f.report.all_skin_tets_remaining, 0);
  EXPECT_TRUE(AllSkinTets(f.aura.T, f.aura.num_skin_vertices).empty());
}

TEST(BodyAura, EveryCastCharacterGetsAPositiveWellShapedAura) {
  const auto& f = SharedBodyAura();
  ASSERT_EQ(f.error, "");
  ASSERT_EQ(f.members.size(), 6u);
  const AuraOptions defaults;
  for (const testing::FittedMember& m : f.members) {
    EXPECT_EQ(m.skin_self_intersections, 0)
        << m.shape.name << ": the body model made a self-intersecting skin (core/body)";
    EXPECT_EQ(m.error, "") << m.shape.name;
    EXPECT_TRUE(m.aura.V.topRows(f.aura.num_skin_vertices) == m.body.skin.V) << m.shape.name;
    EXPECT_EQ(ValidateAuraMesh(m.aura, m.body.skin, defaults.min_tet_volume_m3), "")
        << m.shape.name;
    EXPECT_GT(MinSignedVolume(m.aura.V, m.aura.T), defaults.min_tet_volume_m3) << m.shape.name;
    // Not degenerate; where a heavy body's armpit or crotch closes, the crease tets are
    // squeezed thin (their volumes stay above the bound).
    EXPECT_GT(m.min_dihedral_deg, 0.02) << m.shape.name;
    // m.fit.seconds is timed by aura-bench build, not here (sanitizer builds run slower).
  }
}

TEST(BodyAura, APointAboveTheLeftShoulderCorrespondsInEveryCastCharacter) {
  const auto& f = SharedBodyAura();
  ASSERT_EQ(f.error, "");
  const AuraMesh& a = f.aura;
  const int ns = a.num_skin_vertices;
  const Body& tb = f.model->Template();
  // 5 cm above the top of the template's left shoulder: the highest skin vertex within 4 cm
  // (horizontally) of the left shoulder joint, lifted along +Y.
  const Eigen::Vector3d shoulder = tb.skeleton.rest_positions.row(kLeftShoulder);
  int top = -1;
  for (int v = 0; v < ns; ++v) {
    const Eigen::Vector3d d = a.V.row(v).transpose() - shoulder;
    if (std::hypot(d.x(), d.z()) < 0.04 && d.y() > 0 && (top < 0 || a.V(v, 1) > a.V(top, 1)))
      top = v;
  }
  ASSERT_GE(top, 0);
  const Eigen::Vector3d p = a.V.row(top).transpose() + Eigen::Vector3d(0, 0.05, 0);
  int tet = -1;
  Eigen::Vector4d bary;
  for (int t = 0; t < a.NumTets() && tet < 0; ++t) {
    bary = Barycentric(p, a.V.row(a.T(t, 0)), a.V.row(a.T(t, 1)), a.V.row(a.T(t, 2)),
                       a.V.row(a.T(t, 3)));
    if (ContainsPoint(bary, 1e-9)) tet = t;
  }
  ASSERT_GE(tet, 0) << "the point above the shoulder is not in the aura";
  ASSERT_EQ(f.members.size(), 6u);
  for (const testing::FittedMember& m : f.members) {
    if (!m.error.empty()) {  // reported by EveryCastCharacterGetsAPositiveWellShapedAura
      ADD_FAILURE() << m.shape.name << ": no aura to check: " << m.error;
      continue;
    }
    // Paper eq. (7): the same tet and barycentric weights.
    Eigen::Vector3d q = Eigen::Vector3d::Zero();
    for (int i = 0; i < 4; ++i) q += bary[i] * m.aura.V.row(a.T(tet, i)).transpose();
    const Eigen::Vector3d s = m.body.skeleton.rest_positions.row(kLeftShoulder);
    EXPECT_GT(q.y(), s.y()) << m.shape.name;
    EXPECT_GT(q.x() * s.x(), 0) << m.shape.name << ": on the left side";
    EXPECT_LT(std::abs(q.x() - s.x()), 0.15) << m.shape.name;
    const int v = ClosestSkinVertex(m.aura.V, ns, q);
    const int j = DominantJoint(m.body.weights, v);
    EXPECT_TRUE(j == kLeftShoulder || j == kLeftCollar || j == kSpine3)
        << m.shape.name << ": closest skin vertex " << v << " is dominated by joint "
        << kJointNames[j];
    EXPECT_LT((m.aura.V.row(v).transpose() - q).norm(), 0.08) << m.shape.name;
  }
}

}  // namespace
}  // namespace aura
