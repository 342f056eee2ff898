#include "core/io/skin_joint_mapping.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "core/io/import_status.h"
#include "core/motion/bvh_joint_mapping.h"
#include "core/skeleton/joint_map.h"

namespace aura {
namespace {

std::vector<std::string> Split(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// The 163 bones of MakeHuman's default rig, in the characters README's skin order.
std::vector<std::string> MakeHumanNames() {
  return Split(
      "root pelvis.L upperleg01.L upperleg02.L lowerleg01.L lowerleg02.L foot.L toe1-1.L "
      "toe1-2.L toe2-1.L toe2-2.L toe2-3.L toe3-1.L toe3-2.L toe3-3.L toe4-1.L toe4-2.L "
      "toe4-3.L toe5-1.L toe5-2.L toe5-3.L pelvis.R upperleg01.R upperleg02.R lowerleg01.R "
      "lowerleg02.R foot.R toe1-1.R toe1-2.R toe2-1.R toe2-2.R toe2-3.R toe3-1.R toe3-2.R "
      "toe3-3.R toe4-1.R toe4-2.R toe4-3.R toe5-1.R toe5-2.R toe5-3.R spine05 spine04 "
      "spine03 spine02 breast.L breast.R spine01 clavicle.L shoulder01.L upperarm01.L "
      "upperarm02.L lowerarm01.L lowerarm02.L wrist.L finger1-1.L finger1-2.L finger1-3.L "
      "metacarpal1.L finger2-1.L finger2-2.L finger2-3.L metacarpal2.L finger3-1.L "
      "finger3-2.L finger3-3.L metacarpal3.L finger4-1.L finger4-2.L finger4-3.L "
      "metacarpal4.L finger5-1.L finger5-2.L finger5-3.L clavicle.R shoulder01.R "
      "upperarm01.R upperarm02.R lowerarm01.R lowerarm02.R wrist.R finger1-1.R finger1-2.R "
      "finger1-3.R metacarpal1.R finger2-1.R finger2-2.R finger2-3.R metacarpal2.R "
      "finger3-1.R finger3-2.R finger3-3.R metacarpal3.R finger4-1.R finger4-2.R "
      "finger4-3.R metacarpal4.R finger5-1.R finger5-2.R finger5-3.R neck01 neck02 neck03 "
      "head jaw special04 oris02 oris01 oris06.L oris07.L oris06.R oris07.R tongue00 "
      "tongue01 tongue02 tongue03 tongue04 tongue07.L tongue07.R tongue06.L tongue06.R "
      "tongue05.L tongue05.R levator02.L levator03.L levator04.L levator05.L levator02.R "
      "levator03.R levator04.R levator05.R special01 oris04.L oris03.L oris04.R oris03.R "
      "oris06 oris05 special03 levator06.L levator06.R special06.L special05.L eye.L "
      "orbicularis03.L orbicularis04.L special06.R special05.R eye.R orbicularis03.R "
      "orbicularis04.R temporalis01.L oculi02.L oculi01.L temporalis01.R oculi02.R "
      "oculi01.R temporalis02.L risorius02.L risorius03.L temporalis02.R risorius02.R "
      "risorius03.R ");
}

// A Mixamo rig as exported: every bone, including the end bones no table lists.
std::vector<std::string> MixamoNames(const std::string& prefix) {
  std::vector<std::string> names = {"Hips", "Spine", "Spine1",     "Spine2",
                                    "Neck", "Head",  "HeadTop_End"};
  for (const std::string side : {"Left", "Right"}) {
    for (const char* b :
         {"UpLeg", "Leg", "Foot", "ToeBase", "Toe_End", "Shoulder", "Arm", "ForeArm", "Hand"}) {
      names.push_back(side + b);
    }
    for (const char* f : {"Thumb", "Index", "Middle", "Ring", "Pinky"}) {
      for (int s = 1; s <= 4; ++s) names.push_back(side + "Hand" + f + std::to_string(s));
    }
  }
  for (std::string& n : names) n = prefix + n;
  return names;
}

int Index(const std::vector<std::string>& names, const std::string& name) {
  return static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
}

TEST(JointMap, MakeHumanTableMapsEveryCanonicalJoint) {
  const std::vector<std::string> names = MakeHumanNames();
  ASSERT_EQ(names.size(), 163u);
  const absl::StatusOr<JointMapping> m = DetectJointMap(names);
  ASSERT_TRUE(m.ok()) << m.status().message();
  EXPECT_EQ(m->table_name, "makehuman");
  EXPECT_TRUE(m->missing.empty());
  EXPECT_EQ(m->position_source[kPelvis], Index(names, "spine05"));
  EXPECT_EQ(m->position_source[kLeftWrist], Index(names, "wrist.L"));
  EXPECT_EQ(m->position_source[kRightThumb1], Index(names, "finger1-1.R"));
  EXPECT_EQ(m->position_source[kLeftPinky3], Index(names, "finger5-3.L"));
  EXPECT_EQ(m->position_source[kLeftFoot], Index(names, "toe2-1.L"));
  // The other toe bases feed left_foot's weight but do not move it.
  EXPECT_EQ(m->canonical_of_source[Index(names, "toe5-1.L")], kLeftFoot);
  EXPECT_EQ(m->canonical_of_source[Index(names, "upperarm02.L")], -1);
  EXPECT_EQ(m->canonical_of_source[Index(names, "jaw")], -1);
}

TEST(JointMap, MixamoTableWithAndWithoutNamespace) {
  for (const std::string prefix : {"mixamorig:", "", "mixamorig1:"}) {
    const std::vector<std::string> names = MixamoNames(prefix);
    const absl::StatusOr<JointMapping> m = DetectJointMap(names);
    ASSERT_TRUE(m.ok()) << prefix << ": " << m.status().message();
    EXPECT_EQ(m->table_name, "mixamo");
    EXPECT_EQ(m->position_source[kLeftShoulder], Index(names, prefix + "LeftArm"));
    EXPECT_EQ(m->position_source[kRightRing2], Index(names, prefix + "RightHandRing2"));
    EXPECT_EQ(m->position_source[kSpine3], Index(names, prefix + "Spine2"));
    EXPECT_EQ(m->canonical_of_source[Index(names, prefix + "HeadTop_End")], -1);
  }
}

TEST(JointMap, UnmappableRigListsMissingJoints) {
  std::vector<std::string> names = MixamoNames("mixamorig:");
  names.erase(names.begin() + Index(names, "mixamorig:LeftHand"));
  names.erase(names.begin() + Index(names, "mixamorig:Neck"));
  const absl::StatusOr<JointMapping> m = DetectJointMap(names);
  ASSERT_FALSE(m.ok());
  EXPECT_TRUE(absl::IsFailedPrecondition(m.status()));
  EXPECT_EQ(ImportFailureOf(m.status()), ImportFailure::kUnmappedRig);
  EXPECT_NE(m.status().message().find("mixamo, 50/52"), std::string::npos) << m.status().message();
  EXPECT_NE(m.status().message().find("neck, left_wrist"), std::string::npos)
      << m.status().message();
}

TEST(JointMap, ParsesMapFilesWithComments) {
  const absl::StatusOr<JointMap> t = ParseJointMap(
      "# my rig\n\nroot  pelvis   # the hips\n  arm.L left_shoulder\narm2.L left_shoulder\n",
      "my.map");
  ASSERT_TRUE(t.ok()) << t.status().message();
  ASSERT_EQ(t->entries.size(), 3u);
  EXPECT_EQ(t->entries[0], std::make_pair(std::string("root"), static_cast<int>(kPelvis)));
  // The first of several sources gives the position; all give weight.
  const JointMapping m = ApplyJointMap(t.value(), {"x", "arm2.L", "arm.L", "root"});
  EXPECT_EQ(m.coverage, 2);
  EXPECT_EQ(m.position_source[kLeftShoulder], 2);
  EXPECT_EQ(m.canonical_of_source[1], kLeftShoulder);
  EXPECT_EQ(m.canonical_of_source[0], -1);
  EXPECT_FALSE(ResolveJointMap(t.value(), {"root"}).ok());
}

TEST(JointMap, MapFileErrorsNameFileAndLine) {
  const absl::StatusOr<JointMap> unknown = ParseJointMap("a pelvis\nb left_elbowz\n", "rig.map");
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.status().message(),
            "rig.map: line 2: 'left_elbowz' is not a canonical joint name (see joints.h)");
  const absl::StatusOr<JointMap> single = ParseJointMap("onlyone\n", "rig.map");
  ASSERT_FALSE(single.ok());
  EXPECT_NE(single.status().message().find("line 1"), std::string::npos);
  EXPECT_FALSE(ParseJointMap("a pelvis extra\n", "rig.map").ok());
  EXPECT_FALSE(ParseJointMap("# nothing\n", "rig.map").ok());
  const absl::StatusOr<JointMap> missing = ReadJointMapFile("/nonexistent/rig.map");
  ASSERT_FALSE(missing.ok());
  EXPECT_TRUE(absl::IsNotFound(missing.status())) << missing.status();
  EXPECT_EQ(missing.status().message(), "/nonexistent/rig.map: cannot open joint map file");
}

// One map file serves a skinned rig and a motion clip of the same rig alike: one parser, one
// name-matching rule, so both uses pick the same source joint for every canonical joint.
TEST(JointMap, OneMapFileParsesIdenticallyForSkinsAndClips) {
  const std::string text =
      "# a rig with a namespace\n"
      "Hips pelvis\nLeftUpLeg left_hip\nRightUpLeg right_hip\nLeftLeg left_knee\n"
      "RightLeg right_knee\nLeftFoot left_ankle\nRightFoot right_ankle\nHead head\n"
      "LeftArm left_shoulder\nRightArm right_shoulder\nLeftForeArm left_elbow\n"
      "RightForeArm right_elbow\nLeftHand left_wrist\r\nRightHand\tright_wrist\n";
  const absl::StatusOr<JointMap> map = ParseJointMap(text, "rig.map");
  ASSERT_TRUE(map.ok()) << map.status();
  EXPECT_EQ(map->name, "rig.map");
  ASSERT_EQ(map->entries.size(), 14u);

  // The same rig as a BVH clip: a chain of the map's joints, with a namespace prefix.
  BvhClip clip;
  std::vector<std::string> names;
  for (const auto& [source, joint] : map->entries) {
    BvhJoint j;
    j.name = "rig:" + source;
    // Canonical parent's source joint if listed, else the root: keeps the hierarchy valid.
    int parent = kJointParents[joint];
    while (parent > 0 && std::none_of(map->entries.begin(), map->entries.end(),
                                      [&](const auto& e) { return e.second == parent; })) {
      parent = kJointParents[parent];
    }
    j.parent = -1;
    for (size_t k = 0; k < map->entries.size() && joint != kPelvis; ++k) {
      if (map->entries[k].second == std::max(parent, 0)) j.parent = static_cast<int>(k);
    }
    clip.joints.push_back(j);
    names.push_back(j.name);
  }
  const JointMapping skin = ApplyJointMap(*map, names);
  const absl::StatusOr<BvhJointMapping> motion = MapBvhJoints(clip, *map);
  ASSERT_TRUE(motion.ok()) << motion.status();
  EXPECT_EQ(skin.table_name, motion->map_name);
  EXPECT_EQ(skin.coverage, motion->num_mapped);
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_EQ(skin.position_source[j], motion->source_joint[j]) << kJointNames[j];
  }
  // And the same file's errors read the same for both.
  EXPECT_EQ(ParseJointMap("Hips pelvis\nLeftUpLeg left_hipp\n", "rig.map").status().message(),
            "rig.map: line 2: 'left_hipp' is not a canonical joint name (see joints.h)");
}

TEST(JointMap, BuiltInConventionsAreListedOnceForEachUse) {
  std::vector<std::string> skins, clips;
  for (const JointMap* m : BuiltInJointMaps(JointMapUse::kSkinnedMesh)) skins.push_back(m->name);
  for (const JointMap* m : BuiltInJointMaps(JointMapUse::kMotionClip)) clips.push_back(m->name);
  EXPECT_EQ(skins, (std::vector<std::string>{"makehuman", "mixamo"}));
  EXPECT_EQ(clips, (std::vector<std::string>{"cmu", "poser", "mocap", "canonical"}));
  EXPECT_EQ(CmuJointMap().entries.size(), 28u);
  EXPECT_EQ(CanonicalJointMap().entries.size(), static_cast<size_t>(kNumJoints));
}

}  // namespace
}  // namespace aura
