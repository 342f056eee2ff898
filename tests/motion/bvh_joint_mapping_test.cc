#include "core/motion/bvh_joint_mapping.h"

#include <gtest/gtest.h>

#include "tests/motion/test_skeletons.h"

namespace aura {
namespace {

BvhClip CanonicalClip() {
  return testing::CanonicalBvh(testing::TestSkeleton(false), {Pose()}, 100.0);
}

TEST(BvhJointMapping, ParsesMapFilesWithComments) {
  absl::StatusOr<JointMap> map = ParseJointMap(
      "# my rig\n\nBip_Pelvis pelvis  # the root\r\nBip_L_Thigh\tleft_hip\n", "rig.map");
  ASSERT_TRUE(map.ok()) << map.status();
  ASSERT_EQ(map->entries.size(), 2u);
  EXPECT_EQ(map->entries[1].first, "Bip_L_Thigh");
  EXPECT_EQ(map->entries[1].second, kLeftHip);
  absl::StatusOr<JointMap> bad = ParseJointMap("a pelvis\nb left_thumb9\n", "rig.map");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("rig.map: line 2:"), std::string::npos) << bad.status();
}

TEST(BvhJointMapping, MapsEveryJointOfACanonicalClip) {
  absl::StatusOr<JointMap> map = ParseJointMap(testing::IdentityMapText(), "id");
  ASSERT_TRUE(map.ok());
  const BvhClip clip = CanonicalClip();
  absl::StatusOr<BvhJointMapping> source = MapBvhJoints(clip, *map);
  ASSERT_TRUE(source.ok()) << source.status();
  EXPECT_EQ(source->num_mapped, kNumJoints);
  EXPECT_TRUE(source->unused_source_joints.empty());
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_EQ(clip.joints[source->source_joint[j]].name, kJointNames[j]);
  }
  // Aura's own output is recognised by the built-in canonical map.
  absl::StatusOr<BvhJointMapping> detected = AutoMapBvhJoints(clip);
  ASSERT_TRUE(detected.ok()) << detected.status();
  EXPECT_EQ(detected->map_name, "canonical");
  EXPECT_EQ(detected->num_mapped, kNumJoints);
}

TEST(BvhJointMapping, RejectsMissingRequiredAndContradictoryMaps) {
  const BvhClip clip = CanonicalClip();
  JointMap map{"partial", {{"pelvis", kPelvis}, {"head", kHead}}};
  absl::StatusOr<BvhJointMapping> partial = MapBvhJoints(clip, map);
  ASSERT_FALSE(partial.ok());
  EXPECT_NE(partial.status().message().find("left_hip"), std::string::npos);
  // Swapping knee and ankle contradicts the hierarchy.
  absl::StatusOr<JointMap> swapped = ParseJointMap(testing::IdentityMapText(), "x");
  for (auto& [name, joint] : swapped->entries) {
    if (joint == kLeftKnee)
      joint = kLeftAnkle;
    else if (joint == kLeftAnkle)
      joint = kLeftKnee;
  }
  EXPECT_FALSE(MapBvhJoints(clip, *swapped).ok());
}

TEST(BvhJointMapping, NamespacePrefixesAreIgnoredAndStatureMeasured) {
  BvhClip clip = CanonicalClip();
  for (BvhJoint& j : clip.joints) j.name = "rig:" + j.name;
  absl::StatusOr<BvhJointMapping> source =
      MapBvhJoints(clip, *ParseJointMap(testing::IdentityMapText(), "id"));
  ASSERT_TRUE(source.ok()) << source.status();
  EXPECT_EQ(source->num_mapped, kNumJoints);
  // The head's End Site points up 0.12 m above the head joint (1.55 m); the foot End Sites
  // (0.05 m up from the toes) are not the lowest point: the toes at 0 are.
  EXPECT_NEAR(SourceRestStature(clip, *source), 100 * (1.55 + 0.12), 1e-9);
}

}  // namespace
}  // namespace aura
