// The canonical skeleton with a character's proportions, its pose, and forward kinematics.
//
// Generalized coordinates q = (root position, one local rotation per joint). A joint's local
// rotation acts in its parent's frame; at rest all rotations are the identity and every joint
// frame is parallel to the world axes (see joints.h for units and axes).
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/skeleton/joints.h"

namespace aura {

using JointPositions = Eigen::Matrix<double, kNumJoints, 3, Eigen::RowMajor>;

struct Skeleton {
  // Rest-pose joint positions, metres, character frame (feet on y = 0, facing +Z).
  JointPositions rest_positions = JointPositions::Zero();

  // Offset of `joint` from its parent at rest, parent frame == world axes; zero for the root.
  Eigen::Vector3d RestOffset(int joint) const;
  // Length of the bone from the parent of `joint` to `joint`, metres; zero for the root.
  double BoneLength(int joint) const;
  // All bone lengths indexed by child joint.
  std::array<double, kNumJoints> BoneLengths() const;
  // Sole-to-crown height is a body property; this is the rest height of the head joint.
  double HeadJointHeight() const { return rest_positions(kHead, 1); }
};

// `shape`'s rest bone directions with the given bone lengths (indexed by child joint, metres),
// root at the same place and the lowest joint kept at the same height. Builds a character's
// rest skeleton from another skeleton's proportions when the two rest poses differ (a T-pose
// capture on an A-pose body): motion is mapped by bone directions, so lengths are what count.
Skeleton WithBoneLengths(const Skeleton& shape, const std::array<double, kNumJoints>& lengths);

// Head joint height over stature (Drillis & Contini): what the body model builds with
// (core/body/proportions.h) and what source statures are estimated by when only the head
// joint's height is known.
inline constexpr double kHeadJointStatureFraction = 0.895;

struct Pose {
  // World position of the root joint (pelvis), metres.
  Eigen::Vector3d root_position = Eigen::Vector3d::Zero();
  // Local rotation of each joint relative to its parent (the root's: relative to the world).
  std::array<Eigen::Quaterniond, kNumJoints> local_rotations;

  Pose() { local_rotations.fill(Eigen::Quaterniond::Identity()); }
  static Pose Rest(const Skeleton& skeleton);
};

// World transform of each joint frame for a pose.
struct JointTransforms {
  std::array<Eigen::Matrix3d, kNumJoints> world_rotation;
  std::array<Eigen::Vector3d, kNumJoints> world_position;
};

// Forward kinematics: world frames of all joints. Allocation-free.
void ForwardKinematics(const Skeleton& skeleton, const Pose& pose, JointTransforms* out);

// Skinning matrices, paper eq. (1): world_from_rest_j = T_j(q) T_j(0)^-1, which maps a rest
// point (character frame) rigidly attached to joint j to its world position under the pose.
using SkinningTransforms = std::array<Eigen::Affine3d, kNumJoints>;
void ComputeSkinningTransforms(const Skeleton& skeleton, const JointTransforms& joints,
                               SkinningTransforms* out);

}  // namespace aura
