#include "tests/motion/test_skeletons.h"

#include <cmath>
#include <numbers>

#include "core/motion/bvh_pose.h"

namespace aura::testing {

Skeleton TestSkeleton(bool a_pose, double height, double limb_scale) {
  const double k = height / 1.75;
  JointPositions p = JointPositions::Zero();
  auto set = [&](int j, double x, double y, double z) { p.row(j) << x, y, z; };
  // Left side and midline, T-pose; the right side mirrors it below.
  set(kPelvis, 0, 0.93, 0);
  set(kLeftHip, 0.09, 0.85, 0);
  set(kLeftKnee, 0.10, 0.85 - 0.40 * limb_scale, 0.01);
  set(kLeftAnkle, 0.10, 0.85 - 0.80 * limb_scale, -0.02);
  set(kLeftFoot, 0.11, 0.85 - 0.80 * limb_scale - 0.05, 0.11);
  set(kSpine1, 0, 1.04, -0.01);
  set(kSpine2, 0, 1.17, 0.0);
  set(kSpine3, 0, 1.23, 0.01);
  set(kNeck, 0, 1.45, -0.01);
  set(kHead, 0, 1.55, 0.03);
  set(kLeftCollar, 0.07, 1.37, 0.0);
  set(kLeftShoulder, 0.18, 1.41, -0.01);
  const Eigen::RowVector3d sh = p.row(kLeftShoulder);
  auto arm = [&](int j, double x, double y, double z) {
    p.row(j) = sh + limb_scale * Eigen::RowVector3d(x, y, z);
  };
  arm(kLeftElbow, 0.26, 0, -0.01);
  arm(kLeftWrist, 0.51, 0, 0.0);
  const double finger_z[4] = {0.035, 0.012, -0.03, -0.01};  // index, middle, pinky, ring
  for (int f = 0; f < 4; ++f) {
    const double len = f == 2 ? 0.018 : 0.025;
    for (int s = 0; s < 3; ++s) {
      arm(kLeftIndex1 + 3 * f + s, 0.60 + (f == 1 ? 0.005 : 0) + s * len, 0.0 - 0.003 * s,
          finger_z[f]);
    }
  }
  arm(kLeftThumb1, 0.54, -0.01, 0.03);
  arm(kLeftThumb2, 0.57, -0.015, 0.05);
  arm(kLeftThumb3, 0.60, -0.02, 0.06);
  if (a_pose) {  // arms 40 degrees down about +Z through the shoulder
    const Eigen::Matrix3d down =
        Eigen::AngleAxisd(-40.0 * std::numbers::pi / 180, Eigen::Vector3d::UnitZ())
            .toRotationMatrix();
    for (int j = 0; j < kNumJoints; ++j) {
      bool in_arm = false;
      for (int a = j; a >= 0; a = kJointParents[a]) in_arm |= a == kLeftElbow;
      if (in_arm) p.row(j) = sh + (down * (p.row(j) - sh).transpose()).transpose();
    }
  }
  for (int j = 0; j < kNumJoints; ++j) {
    const int m = MirrorJoint(j);
    if (m != j && p(j, 0) > 0) p.row(m) << -p(j, 0), p(j, 1), p(j, 2);
  }
  Skeleton s;
  s.rest_positions = k * p;
  return s;
}

Pose RandomPose(const Skeleton& skeleton, std::mt19937& rng, double max_angle_rad) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Pose pose = Pose::Rest(skeleton);
  for (int j = 0; j < kNumJoints; ++j) {
    const Eigen::Vector3d axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    pose.local_rotations[j] = Eigen::AngleAxisd(max_angle_rad * u(rng), axis);
  }
  pose.root_position += Eigen::Vector3d(u(rng), 0.05 * u(rng), u(rng));
  return pose;
}

BvhClip CanonicalBvh(const Skeleton& rest, const std::vector<Pose>& poses, double units_per_metre) {
  BvhClip clip;
  clip.frame_time_s = 1.0 / 30;
  std::vector<int> order;  // canonical joint of each BVH joint
  std::vector<int> bvh_of(kNumJoints, -1);
  auto visit = [&](auto&& self, int j) -> void {
    BvhJoint joint;
    joint.name = std::string(kJointNames[j]);
    joint.parent = j == 0 ? -1 : bvh_of[kJointParents[j]];
    joint.offset = units_per_metre * rest.RestOffset(j);
    using C = BvhChannel;
    joint.channels = {C::kZrotation, C::kXrotation, C::kYrotation};
    if (j == 0)
      joint.channels.insert(joint.channels.begin(), {C::kXposition, C::kYposition, C::kZposition});
    bvh_of[j] = static_cast<int>(order.size());
    order.push_back(j);
    clip.joints.push_back(joint);
    bool leaf = true;
    for (int c = 0; c < kNumJoints; ++c) {
      if (kJointParents[c] == j) {
        leaf = false;
        self(self, c);
      }
    }
    if (leaf) {
      BvhJoint& me = clip.joints[bvh_of[j]];
      me.has_end_site = true;
      me.end_site = j == kHead ? Eigen::Vector3d(0, 0.12 * units_per_metre, 0)
                               : Eigen::Vector3d(0.6 * rest.RestOffset(j));
      if (j == kLeftFoot || j == kRightFoot)
        me.end_site = Eigen::Vector3d(0, 0, 0.05 * units_per_metre);
    }
  };
  visit(visit, 0);
  int column = 0;
  for (BvhJoint& j : clip.joints) {
    j.first_channel = column;
    column += static_cast<int>(j.channels.size());
  }
  clip.frames.resize(static_cast<Eigen::Index>(poses.size()), column);
  for (size_t f = 0; f < poses.size(); ++f) {
    for (size_t b = 0; b < order.size(); ++b) {
      const int j = order[b];
      const Eigen::Vector3d zxy =
          poses[f].local_rotations[j].toRotationMatrix().eulerAngles(2, 0, 1) * 180 /
          std::numbers::pi;
      int c = clip.joints[b].first_channel;
      if (j == 0) {
        for (int k = 0; k < 3; ++k)
          clip.frames(f, c++) = units_per_metre * poses[f].root_position[k];
      }
      for (int k = 0; k < 3; ++k) clip.frames(f, c++) = zxy[k];
    }
  }
  return clip;
}

std::string IdentityMapText() {
  std::string text = "# canonical names map onto themselves\n";
  for (std::string_view name : kJointNames)
    text += std::string(name) + " " + std::string(name) + "\n";
  return text;
}

}  // namespace aura::testing
