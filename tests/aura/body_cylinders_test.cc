// Integration: the bounding cylinders of every cast character's aura (paper section 4,
// "Bounding geometry") hold its LBS-deformed skin and aura in poses not used to size them.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/aura/body_parts.h"
#include "core/aura/pose_sampler.h"
#include "core/skinning/linear_blend.h"
#include "tests/aura/body_aura_fixture.h"

namespace aura {
namespace {

// As the character pipeline (core/character/character_builder.cc) sizes them.
constexpr int kSizingPoses = 96;
constexpr uint32_t kSizingSeed = 20180416;

TEST(BodyCylinders, HoldEveryCastCharactersSkinAndAuraInHeldOutPoses) {
  const auto& f = testing::SharedBodyAura();
  ASSERT_EQ(f.error, "");
  ASSERT_EQ(f.members.size(), 6u);
  for (const testing::FittedMember& m : f.members) {
    if (!m.error.empty()) {  // reported by EveryCastCharacterGetsAPositiveWellShapedAura
      ADD_FAILURE() << m.shape.name << ": no aura to check: " << m.error;
      continue;
    }
    const AuraMesh& c = m.aura;
    const PartCylinders cyl = ComputePartCylinders(
        m.body.skeleton, c, SamplePlausiblePoses(m.body.skeleton, kSizingPoses, kSizingSeed));
    JointTransforms jt;
    SkinningTransforms xf;
    Vertices x;
    int outside_inner = 0, outside_outer = 0, checked = 0;
    for (const Pose& pose : SamplePlausiblePoses(m.body.skeleton, 100, 7)) {
      ForwardKinematics(m.body.skeleton, pose, &jt);
      ComputeSkinningTransforms(m.body.skeleton, jt, &xf);
      SkinVertices(c.weights, xf, c.V, &x);
      for (int v = 0; v < x.rows(); ++v) {
        const int p = c.vertex_part[v];
        if (v < c.num_skin_vertices) outside_inner += !cyl.inner[p].Contains(x.row(v), jt);
        outside_outer += !cyl.outer[p].Contains(x.row(v), jt);
        ++checked;
      }
    }
    EXPECT_EQ(outside_inner, 0) << m.shape.name;
    EXPECT_EQ(outside_outer, 0) << m.shape.name;
    EXPECT_GT(checked, 100 * c.NumVertices() - 1);
    // Not absurdly large either: a forearm's outer cylinder is about the forearm plus the
    // 0.12 m shell, well under half a metre in radius.
    EXPECT_LT(cyl.outer[kPartLeftForearm].radius_m, 0.35) << m.shape.name;
    EXPECT_LT(cyl.inner[kPartLeftForearm].radius_m, cyl.outer[kPartLeftForearm].radius_m);
  }
}

}  // namespace
}  // namespace aura
