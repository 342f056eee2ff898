#include "core/scene/scene_poses.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/body/proportions.h"

namespace aura::scene {
namespace {

using V3 = Eigen::Vector3d;
using Q = Eigen::Quaterniond;
using Eigen::AngleAxisd;

constexpr double kDeg = std::numbers::pi / 180;

}  // namespace

void SetWorldRotation(const JointTransforms& joints, int joint,
                      const Eigen::Matrix3d& world_rotation, Pose* pose) {
  const int parent = kJointParents[joint];
  const Eigen::Matrix3d parent_rot =
      parent < 0 ? Eigen::Matrix3d::Identity() : joints.world_rotation[parent];
  pose->local_rotations[joint] = Q(parent_rot.transpose() * world_rotation).normalized();
}

Pose StancePose(const Skeleton& skeleton, const Eigen::Vector2d& root_xz, bool facing_b,
                double lean_rad) {
  Pose pose = Pose::Rest(skeleton);
  pose.root_position = V3(root_xz.x(), skeleton.rest_positions(kPelvis, 1), root_xz.y());
  if (facing_b) pose.local_rotations[kPelvis] = Q(AngleAxisd(std::numbers::pi, V3::UnitY()));
  for (int j : {kSpine1, kSpine2, kSpine3}) {
    pose.local_rotations[j] = Q(AngleAxisd(lean_rad / 3, V3::UnitX()));
  }
  // Keep the head level: undo the lean at the neck.
  pose.local_rotations[kNeck] = Q(AngleAxisd(-0.6 * lean_rad, V3::UnitX()));
  // Arms: 40 degrees below horizontal at rest -> about 72; elbows bent 12 degrees forward,
  // palms turned toward the thighs.
  pose.local_rotations[kLeftShoulder] = Q(AngleAxisd(-32 * kDeg, V3::UnitZ()));
  pose.local_rotations[kRightShoulder] = Q(AngleAxisd(32 * kDeg, V3::UnitZ()));
  for (bool left : {true, false}) {
    const int elbow = left ? kLeftElbow : kRightElbow;
    const V3 upper = skeleton.RestOffset(elbow).normalized();
    // Bend about the axis across the arm (in the rest frame of the upper arm).
    const V3 bend_axis = upper.cross(V3::UnitZ()).normalized();
    pose.local_rotations[elbow] = Q(AngleAxisd(12 * kDeg, bend_axis));
  }
  return pose;
}

void CurlFingers(const Skeleton& skeleton, bool left, double amount, Pose* pose) {
  const HandFrame hf = HandFrameOf(skeleton, left);
  const V3 axis = hf.u.cross(hf.n).normalized();  // turns u toward n: fingers into the palm
  const int first = left ? kLeftIndex1 : kRightIndex1;
  for (int finger = 0; finger < 4; ++finger) {
    const double angles[3] = {85 * kDeg, 95 * kDeg, 60 * kDeg};
    for (int seg = 0; seg < 3; ++seg) {
      pose->local_rotations[first + 3 * finger + seg] = Q(AngleAxisd(amount * angles[seg], axis));
    }
  }
  const int thumb = left ? kLeftThumb1 : kRightThumb1;
  pose->local_rotations[thumb + 1] = Q(AngleAxisd(amount * 30 * kDeg, axis));
  pose->local_rotations[thumb + 2] = Q(AngleAxisd(amount * 30 * kDeg, axis));
}

void ReachArm(const Skeleton& skeleton, bool left, const V3& wrist_target,
              const Eigen::Matrix3d& wrist_rotation, const V3& pole, Pose* pose) {
  const int shoulder = left ? kLeftShoulder : kRightShoulder;
  const int elbow = left ? kLeftElbow : kRightElbow;
  const int wrist = left ? kLeftWrist : kRightWrist;
  JointTransforms j;
  ForwardKinematics(skeleton, *pose, &j);
  const V3 S = j.world_position[shoulder];
  const double l1 = skeleton.BoneLength(elbow), l2 = skeleton.BoneLength(wrist);
  V3 to = wrist_target - S;
  const double d = std::clamp(to.norm(), std::abs(l1 - l2) + 1e-3, (l1 + l2) * 0.995);
  const V3 dir = to.normalized();
  V3 side = pole - pole.dot(dir) * dir;
  if (side.norm() < 1e-6) side = dir.unitOrthogonal();
  side.normalize();
  const double cos_a = std::clamp((l1 * l1 + d * d - l2 * l2) / (2 * l1 * d), -1.0, 1.0);
  const V3 E = S + l1 * (cos_a * dir + std::sqrt(1 - cos_a * cos_a) * side);
  const V3 W = S + d * dir;

  const V3 upper_now = j.world_position[elbow] - S;
  SetWorldRotation(
      j, shoulder,
      Q::FromTwoVectors(upper_now, E - S).toRotationMatrix() * j.world_rotation[shoulder], pose);
  ForwardKinematics(skeleton, *pose, &j);
  const V3 fore_now = j.world_position[wrist] - j.world_position[elbow];
  SetWorldRotation(j, elbow,
                   Q::FromTwoVectors(fore_now, W - E).toRotationMatrix() * j.world_rotation[elbow],
                   pose);
  ForwardKinematics(skeleton, *pose, &j);
  SetWorldRotation(j, wrist, wrist_rotation, pose);
}

}  // namespace aura::scene
