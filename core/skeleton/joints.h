// The canonical 52-joint skeleton: SMPL-H order and names. Joint 0 (pelvis) is the root.
//
// Conventions used everywhere in Aura: metres, +Y up, right-handed, the character faces +Z at
// rest, so its left side is at +X. A joint's local frame is parallel to the world axes in the
// rest pose (every rest rotation is the identity), as in SMPL.
#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace aura {

inline constexpr int kNumJoints = 52;

// Joint indices, in SMPL-H order.
enum Joint : int {
  kPelvis = 0, kLeftHip, kRightHip, kSpine1, kLeftKnee, kRightKnee, kSpine2, kLeftAnkle,
  kRightAnkle, kSpine3, kLeftFoot, kRightFoot, kNeck, kLeftCollar, kRightCollar, kHead,
  kLeftShoulder, kRightShoulder, kLeftElbow, kRightElbow, kLeftWrist, kRightWrist,
  // 15 per hand: index, middle, pinky, ring, thumb; three segments each, left hand first.
  kLeftIndex1, kLeftIndex2, kLeftIndex3, kLeftMiddle1, kLeftMiddle2, kLeftMiddle3,
  kLeftPinky1, kLeftPinky2, kLeftPinky3, kLeftRing1, kLeftRing2, kLeftRing3,
  kLeftThumb1, kLeftThumb2, kLeftThumb3,
  kRightIndex1, kRightIndex2, kRightIndex3, kRightMiddle1, kRightMiddle2, kRightMiddle3,
  kRightPinky1, kRightPinky2, kRightPinky3, kRightRing1, kRightRing2, kRightRing3,
  kRightThumb1, kRightThumb2, kRightThumb3,
};

// Names exactly as SMPL-H spells them.
inline constexpr std::array<std::string_view, kNumJoints> kJointNames = {
    "pelvis",        "left_hip",       "right_hip",      "spine1",         "left_knee",
    "right_knee",    "spine2",         "left_ankle",     "right_ankle",    "spine3",
    "left_foot",     "right_foot",     "neck",           "left_collar",    "right_collar",
    "head",          "left_shoulder",  "right_shoulder", "left_elbow",     "right_elbow",
    "left_wrist",    "right_wrist",    "left_index1",    "left_index2",    "left_index3",
    "left_middle1",  "left_middle2",   "left_middle3",   "left_pinky1",    "left_pinky2",
    "left_pinky3",   "left_ring1",     "left_ring2",     "left_ring3",     "left_thumb1",
    "left_thumb2",   "left_thumb3",    "right_index1",   "right_index2",   "right_index3",
    "right_middle1", "right_middle2",  "right_middle3",  "right_pinky1",   "right_pinky2",
    "right_pinky3",  "right_ring1",    "right_ring2",    "right_ring3",    "right_thumb1",
    "right_thumb2",  "right_thumb3",
};

// Parent of each joint; -1 for the root. Every parent precedes its children.
inline constexpr std::array<int, kNumJoints> kJointParents = {
    -1, 0,  0,  0,  1,  2,  3,  4,  5,  6,  7,  8,  9,  9,  9,  12, 13, 14,
    16, 17, 18, 19,
    20, 22, 23, 20, 25, 26, 20, 28, 29, 20, 31, 32, 20, 34, 35,  // left hand
    21, 37, 38, 21, 40, 41, 21, 43, 44, 21, 46, 47, 21, 49, 50,  // right hand
};

// The joint mirrored across the body's sagittal plane (x -> -x); itself on the midline.
int MirrorJoint(int joint);

// Index of the joint called `name`, if any.
std::optional<int> JointByName(std::string_view name);

}  // namespace aura
