// Evaluating a BVH clip: channel values -> local joint transforms -> world joint frames.
//
// Conventions (those of every BVH exporter we know): a joint's rotation channels, read in file
// order c1 c2 c3, give R = R_c1(a1) R_c2(a2) R_c3(a3) with angles in degrees, acting in the
// parent's frame (so "Zrotation Xrotation Yrotation" is R = Rz Rx Ry). Its translation is
// OFFSET plus its position channels (missing ones are zero), so a root with a zero OFFSET
// carries its world position in the channels and a non-root joint with position channels
// moves away from its rest offset. With all channels zero (the BVH rest pose) every joint
// frame is parallel to the world axes: p_world = R_parent ... (R_joint v + t_joint).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "core/motion/bvh.h"

namespace aura {

// Per-joint transform relative to the parent, file units.
struct BvhLocalPose {
  std::vector<Eigen::Quaterniond> rotation;
  std::vector<Eigen::Vector3d> translation;
};

// World frame of each joint, file units and the file's axes.
struct BvhWorldPose {
  std::vector<Eigen::Matrix3d> rotation;  // world_from_joint
  std::vector<Eigen::Vector3d> position;
};

// Rotation of `joint` from its channel values (`values` points at its first channel).
Eigen::Quaterniond BvhJointRotation(const BvhJoint& joint, const double* values);

// Local transforms of frame `frame` (0 <= frame < clip.NumFrames(), asserted). `out` is
// resized on first use; later calls on the same clip allocate nothing.
void EvaluateBvhFrame(const BvhClip& clip, int frame, BvhLocalPose* out);
// The rest pose: identity rotations, translations = offsets.
void BvhRestPose(const BvhClip& clip, BvhLocalPose* out);

// Forward kinematics in the file's units. Allocation-free once `out` is sized.
void BvhForwardKinematics(const BvhClip& clip, const BvhLocalPose& local, BvhWorldPose* out);

// World position of `joint`'s End Site (the joint's own position if it has none).
Eigen::Vector3d BvhEndSitePosition(const BvhClip& clip, const BvhWorldPose& world, int joint);

// The lowest height (file units, Y up) of any joint or End Site of `world`: where the floor
// is under a rest pose.
double BvhLowestHeight(const BvhClip& clip, const BvhWorldPose& world);

}  // namespace aura
