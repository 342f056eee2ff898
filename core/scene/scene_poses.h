// Hand-built poses of the scene author: a relaxed stance from which the arms reach, a fist,
// and an analytic two-bone reach that places a wrist (position and orientation) with the
// elbow toward a hint. They give the bone-direction and joint-angle targets of the IK
// (ik_types.h) and its warm starts; the IK then makes the contact exact.
//
// Units and frames: metres, radians, world frame; rotations as in skeleton.h.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/skeleton/skeleton.h"

namespace aura::scene {

// Standing at `root_xz` (world X, Z of the pelvis; its height is the rest one), facing +Z
// (facing_b false) or -Z (true), arms lowered from the A-pose to hang beside the body with the
// elbows slightly bent, the spine leaning forward by `lean_rad`.
Pose StancePose(const Skeleton& skeleton, const Eigen::Vector2d& root_xz, bool facing_b,
                double lean_rad);

// Curls the four fingers of one hand toward the palm by `amount` (0 open .. 1 fist), the
// thumb a little, in place.
void CurlFingers(const Skeleton& skeleton, bool left, double amount, Pose* pose);

// Sets joint's world rotation to `world_rotation` (children follow). `joints`: FK of *pose.
void SetWorldRotation(const JointTransforms& joints, int joint,
                      const Eigen::Matrix3d& world_rotation, Pose* pose);

// Two-bone reach of one arm: wrist joint to `wrist_target` (clamped to the arm's reach), the
// elbow on the side of `pole` (world direction), the wrist frame to `wrist_rotation` (world).
void ReachArm(const Skeleton& skeleton, bool left, const Eigen::Vector3d& wrist_target,
              const Eigen::Matrix3d& wrist_rotation, const Eigen::Vector3d& pole, Pose* pose);

}  // namespace aura::scene
