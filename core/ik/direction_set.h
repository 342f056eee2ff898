// The direction vectors d_i of the pose-preservation energy Ed (paper eq. 11): the internal
// bones, two axes of the root frame, and one axis of each end effector's frame.
//
// Every entry is d = R_world(frame_joint) * local, a unit world vector (zero for a zero-length
// bone), so its derivative under the solver's increments is d(d)/d(delta_j) = -[d]_x R_world(j)
// for every j that is an ancestor-or-self of frame_joint (see point_jacobian.h).
// The layout is fixed, so the targets of a source pose line up with any target skeleton:
//   [0, 51)   bone of child joint c = i + 1 (parent(c) -> c): frame = parent(c), local = unit
//             rest offset of c.
//   51, 52    root frame X and Y axes (frame = pelvis).
//   53 + e    end effector e's axis (DirectionOptions::effectors).
#pragma once

#include <array>

#include <Eigen/Core>

#include "core/skeleton/joints.h"
#include "core/skeleton/skeleton.h"

namespace aura::ik {

inline constexpr int kNumBoneDirections = kNumJoints - 1;
inline constexpr int kMaxEffectors = 8;
inline constexpr int kMaxDirections = kNumBoneDirections + 2 + kMaxEffectors;

// An end effector: an axis fixed in the joint's frame (at rest parallel to the world axes).
struct EffectorAxis {
  int joint = kHead;
  Eigen::Vector3d local_axis = Eigen::Vector3d::UnitZ();  // unit
  double alpha = 2.0;
};

struct DirectionOptions {
  // alpha of the bone ending at each joint (index = child joint; entry 0 unused). Higher for
  // the bones that end at the end effectors.
  std::array<double, kNumJoints> bone_alpha = [] {
    std::array<double, kNumJoints> a;
    a.fill(1.0);
    for (int j : {kLeftWrist, kRightWrist, kLeftAnkle, kRightAnkle, kLeftFoot, kRightFoot, kHead})
      a[j] = 2.0;
    return a;
  }();
  double root_axis_alpha = 2.0;
  // Defaults: hands (wrist frame Y: the palm normal, perpendicular to the arm), feet (ankle
  // frame X: the foot's roll about its forward bone), head (Z: the facing direction).
  std::array<EffectorAxis, kMaxEffectors> effectors = {
      EffectorAxis{kLeftWrist, Eigen::Vector3d::UnitY(), 2.0},
      EffectorAxis{kRightWrist, Eigen::Vector3d::UnitY(), 2.0},
      EffectorAxis{kLeftAnkle, Eigen::Vector3d::UnitX(), 2.0},
      EffectorAxis{kRightAnkle, Eigen::Vector3d::UnitX(), 2.0},
      EffectorAxis{kHead, Eigen::Vector3d::UnitZ(), 2.0}};
  int num_effectors = 5;
};

struct DirectionEntry {
  int frame_joint = 0;
  Eigen::Vector3d local = Eigen::Vector3d::Zero();  // in frame_joint's frame
  double alpha = 0;
};

// The entries for one skeleton (its rest offsets give the bone vectors).
struct DirectionSet {
  std::array<DirectionEntry, kMaxDirections> entries;
  int size = 0;
};
DirectionSet MakeDirectionSet(const Skeleton& skeleton, const DirectionOptions& options);

// d-hat of eq. (11), world unit vectors, in the DirectionSet layout.
struct DirectionTargets {
  std::array<Eigen::Vector3d, kMaxDirections> d;
  DirectionTargets() { d.fill(Eigen::Vector3d::Zero()); }
};

// The directions of `set` under the joint frames `joints` (e.g. the source pose's): the Ed
// targets of a frame. Allocation-free.
void ComputeDirections(const DirectionSet& set, const JointTransforms& joints,
                       DirectionTargets* out);

// Convenience: forward kinematics of the source skeleton and pose, then ComputeDirections.
DirectionTargets DirectionTargetsFromPose(const Skeleton& source, const Pose& source_pose,
                                          const DirectionOptions& options);

}  // namespace aura::ik
