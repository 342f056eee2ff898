// Which BVH joint plays which canonical joint (joints.h): a joint map (core/skeleton/
// joint_map.h: the map type, its file format, the name matching and the built-in maps)
// applied to a clip and validated against its hierarchy.
//
// A canonical joint may be listed several times with alternative source names (CMU
// conversions spell the finger "LFingers" or "LeftHandIndex1"); the first one present in the
// clip wins. A source joint is mapped to the
// canonical joint whose POSITION it shares: its rotation drives the bone that starts there
// (CMU "LeftUpLeg" is left_hip, Poser "lThigh" is left_hip). Source joints not in the map
// (CMU "LHipJoint", "LowerBack", "Neck"; Poser "lButtock", eyes) still move their children
// through forward kinematics; they only have no canonical counterpart.
//
// Canonical joints without a source joint are filled by the retargeter
// (bone_direction_retarget.h): inside a chain (spine2 when the source has two spine joints)
// they keep the identity local rotation and their parent aims at the next mapped joint, so
// the pair moves as one straight bone; beyond the last mapped joint (third finger segments,
// fingers of a one-finger CMU hand) they keep the identity, i.e. stay as at rest.
//
// Source skeletons are assumed to be in the canonical axes at rest: +Y up, facing +Z, left at
// +X (true of CMU, Poser/Daz and MotionBuilder exports); units are arbitrary.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "absl/status/statusor.h"
#include "core/motion/bvh.h"
#include "core/skeleton/joint_map.h"
#include "core/skeleton/joints.h"

namespace aura {

// Canonical joints every map must provide: without them there is no body to retarget.
inline constexpr std::array<int, 14> kRequiredSourceJoints = {
    kPelvis, kLeftHip,      kRightHip,      kLeftKnee,  kRightKnee,  kLeftAnkle, kRightAnkle,
    kHead,   kLeftShoulder, kRightShoulder, kLeftElbow, kRightElbow, kLeftWrist, kRightWrist};

// A joint map applied to one clip.
struct BvhJointMapping {
  std::string map_name;
  std::array<int, kNumJoints> source_joint;  // BVH joint index per canonical joint, -1: none
  int num_mapped = 0;
  std::vector<std::string> unused_source_joints;  // BVH joints no canonical joint names
};

// Applies `map` to `clip`'s joint names (JointNameMatcher: exact, else after dropping a
// "namespace:" prefix).
// INVALID_ARGUMENT when a required joint is missing, a source joint is named twice, or the
// mapped joints contradict the BVH hierarchy (a canonical child whose source joint is not a
// descendant of its canonical parent's source joint).
absl::StatusOr<BvhJointMapping> MapBvhJoints(const BvhClip& clip, const JointMap& map);

// The built-in motion-clip map (BuiltInJointMaps(kMotionClip)) that validates and maps the
// most canonical joints.
absl::StatusOr<BvhJointMapping> AutoMapBvhJoints(const BvhClip& clip);

// Sole-to-crown height of the source skeleton at its BVH rest pose, file units: from the lowest
// joint or End Site to the crown. The crown is the head's End Site when it points up (CMU,
// MotionBuilder); otherwise (Poser: only the eyes end there) the head joint is taken to sit at
// 0.895 of the stature, Drillis & Contini's fraction (as core/body/proportions.h).
double SourceRestStature(const BvhClip& clip, const BvhJointMapping& source);

}  // namespace aura
