// Joint maps: which joint of a source rig plays which canonical joint (joints.h). One map
// type, one file format, one name-matching rule and the one list of built-in conventions,
// shared by the glTF import (core/io/skin_joint_mapping.h: skinned-mesh rigs) and the motion
// readers (core/motion/bvh_joint_mapping.h: BVH clips). How a map is applied differs by use
// and is documented there.
//
// A JointMap lists (source name, canonical joint) pairs in order. A canonical joint may be
// listed several times: for a skin the first present source gives the position and the
// others fold their weight into it (MakeHuman's five toe bases all feed left_foot); for a
// clip the entries are alternative spellings and the first present one wins (CMU's
// "LFingers" or "LeftHandIndex1").
//
// Name matching (JointNameMatcher): exact, else after dropping a namespace prefix up to the
// last ':' of the source name ("mixamorig:LeftArm", "mixamorig1:LeftArm", "rig:LeftArm" ->
// "LeftArm"). Exact matches win; among several matches the first source joint wins.
//
// Map file format, for rigs without a built-in map:
//   # comment to end of line; blank lines ignored
//   <source_name> <canonical_name>      e.g. "Bip01_L_UpperArm left_shoulder"
// Names are whitespace-separated (spaces, tabs, a trailing '\r') and may not contain spaces;
// canonical names are those of kJointNames. Order matters as said above.
//
// Built-in conventions (joint_map.cc documents each entry): MakeHuman and Mixamo (skinned
// rigs); CMU, Poser/Daz, MotionBuilder-style and Aura's own canonical names (motion clips).
// Adding a convention is one builder and one row of the list in joint_map.cc.
#pragma once

#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "absl/status/statusor.h"
#include "core/skeleton/joints.h"

namespace aura {

struct JointMap {
  std::string name;  // "makehuman", "mixamo", "cmu", ..., or the map file's path
  std::vector<std::pair<std::string, int>> entries;  // source name -> canonical joint index
};

// Parses the map file format above. `label` names the source in error messages, which read
// "<label>: line <n>: <what is wrong>" (INVALID_ARGUMENT), also for a map without entries.
absl::StatusOr<JointMap> ParseJointMap(std::string_view text, std::string_view label);
// NOT_FOUND ("<path>: cannot open joint map file") when the file cannot be read.
absl::StatusOr<JointMap> ReadJointMapFile(const std::string& path);

// The built-in conventions.
const JointMap& MakeHumanJointMap();      // MakeHuman 1.x default rig (163 bones)
const JointMap& MixamoJointMap();         // Mixamo, names with or without "mixamorig:"
const JointMap& CmuJointMap();            // CMU cgspeed BVH conversion: Hips, LeftUpLeg, ...
const JointMap& PoserJointMap();          // Poser/Daz BVH: hip, abdomen, chest, lThigh, ...
const JointMap& MotionBuilderJointMap();  // "mocap": Hips, Ab, Chest, LeftHip, ...
const JointMap& CanonicalJointMap();      // the SMPL-H names themselves (canonical_clip.h)

// What a built-in map is tried on when no map is given.
enum class JointMapUse { kSkinnedMesh, kMotionClip };

// The built-in maps auto-detection tries for `use`, in order (ties go to the earlier one).
std::vector<const JointMap*> BuiltInJointMaps(JointMapUse use);

// "mixamorig:LeftArm" -> "LeftArm"; a name without ':' is returned as it is.
std::string_view StripJointNamespace(std::string_view name);

// The name-matching rule over one rig's source joint names. Keeps views into `names`, which
// must outlive it.
class JointNameMatcher {
 public:
  explicit JointNameMatcher(const std::vector<std::string>& names);
  JointNameMatcher(std::vector<std::string>&&) = delete;  // it would keep views into a temporary
  // Index into `names` of the joint `map_name` names, -1 if none.
  int Find(std::string_view map_name) const;

 private:
  std::unordered_map<std::string_view, int> exact_, stripped_;
};

}  // namespace aura
