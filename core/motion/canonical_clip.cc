#include "core/motion/canonical_clip.h"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "core/motion/bvh_pose.h"

namespace aura {
namespace {

constexpr double kDegPerRad = 180.0 / M_PI;

// R = Rz(z) Ry(y) Rx(x), angles in degrees, each unwrapped to within 180 of `previous`.
Eigen::Vector3d ZyxDegrees(const Eigen::Quaterniond& q, const Eigen::Vector3d& previous) {
  const Eigen::Matrix3d r = q.normalized().toRotationMatrix();
  const double y = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  const double z = std::atan2(r(1, 0), r(0, 0));
  const double x = std::atan2(r(2, 1), r(2, 2));
  Eigen::Vector3d zyx = Eigen::Vector3d(z, y, x) * kDegPerRad;
  for (int i : {0, 2}) {  // z and x wrap; y is in [-90, 90]
    zyx[i] += 360.0 * std::round((previous[i] - zyx[i]) / 360.0);
  }
  return zyx;
}

// Canonical joints in depth-first order from the pelvis, children in index order.
std::vector<int> DepthFirstOrder() {
  std::vector<std::vector<int>> children(kNumJoints);
  for (int j = 1; j < kNumJoints; ++j) children[kJointParents[j]].push_back(j);
  std::vector<int> order;
  std::vector<int> stack = {kPelvis};
  while (!stack.empty()) {
    const int j = stack.back();
    stack.pop_back();
    order.push_back(j);
    for (auto it = children[j].rbegin(); it != children[j].rend(); ++it) stack.push_back(*it);
  }
  return order;
}

}  // namespace

BvhClip MakeCanonicalClip(const Skeleton& skeleton, const std::vector<Pose>& poses,
                          double frame_time_s) {
  const std::vector<int> order = DepthFirstOrder();
  std::vector<int> bvh_index(kNumJoints, -1);
  std::vector<bool> has_child(kNumJoints, false);
  for (int j = 1; j < kNumJoints; ++j) has_child[kJointParents[j]] = true;

  BvhClip clip;
  clip.frame_time_s = frame_time_s;
  int channel = 0;
  for (int j : order) {
    BvhJoint joint;
    joint.name = std::string(kJointNames[j]);
    joint.parent = kJointParents[j] < 0 ? -1 : bvh_index[kJointParents[j]];
    joint.offset = skeleton.RestOffset(j);
    if (j == kPelvis) {
      joint.channels = {BvhChannel::kXposition, BvhChannel::kYposition, BvhChannel::kZposition};
    }
    joint.channels.insert(joint.channels.end(),
                          {BvhChannel::kZrotation, BvhChannel::kYrotation, BvhChannel::kXrotation});
    joint.first_channel = channel;
    channel += static_cast<int>(joint.channels.size());
    if (!has_child[j]) {
      joint.has_end_site = true;
      const Eigen::Vector3d bone = skeleton.RestOffset(j);
      // Fingertips and toes continue their bone; the head gets its crown above it.
      joint.end_site = j == kHead ? Eigen::Vector3d(0, 0.12, 0) : 0.8 * bone;
    }
    bvh_index[j] = static_cast<int>(clip.joints.size());
    clip.joints.push_back(std::move(joint));
  }

  clip.frames.setZero(static_cast<Eigen::Index>(poses.size()), channel);
  std::vector<Eigen::Vector3d> previous(kNumJoints, Eigen::Vector3d::Zero());
  for (size_t f = 0; f < poses.size(); ++f) {
    for (int j : order) {
      const BvhJoint& joint = clip.joints[bvh_index[j]];
      int c = joint.first_channel;
      if (j == kPelvis) {
        clip.frames.row(f).segment<3>(c) = poses[f].root_position.transpose();
        c += 3;
      }
      previous[j] = ZyxDegrees(poses[f].local_rotations[j], previous[j]);
      clip.frames.row(f).segment<3>(c) = previous[j].transpose();
    }
  }
  return clip;
}

absl::StatusOr<CanonicalMotion> ReadCanonicalClip(const BvhClip& clip, double metres_per_unit) {
  std::vector<int> bvh_of(kNumJoints, -1);
  for (int j = 0; j < kNumJoints; ++j) {
    bvh_of[j] = clip.JointIndex(kJointNames[j]);
    if (bvh_of[j] < 0) {
      return absl::InvalidArgumentError(
          absl::StrCat("not a canonical clip: joint '", std::string(kJointNames[j]), "' missing"));
    }
    if (j > 0 && clip.joints[bvh_of[j]].parent != bvh_of[kJointParents[j]]) {
      return absl::InvalidArgumentError(absl::StrCat(
          "not a canonical clip: joint '", std::string(kJointNames[j]), "' has another parent"));
    }
  }
  if (static_cast<int>(clip.joints.size()) != kNumJoints) {
    return absl::InvalidArgumentError(absl::StrCat("not a canonical clip: ", clip.joints.size(),
                                                   " joints, expected ", kNumJoints));
  }
  CanonicalMotion out;
  out.frame_time_s = clip.frame_time_s;
  for (int j = 1; j < kNumJoints; ++j) {
    out.skeleton.rest_positions.row(j) =
        out.skeleton.rest_positions.row(kJointParents[j]) +
        metres_per_unit * clip.joints[bvh_of[j]].offset.transpose();
  }
  // The root's rest position is not in a BVH file: the lowest joint is put on the ground
  // (callers that know the true rest height of the pelvis set it themselves).
  const double lowest = out.skeleton.rest_positions.col(1).minCoeff();
  out.skeleton.rest_positions.col(1).array() -= lowest;

  BvhLocalPose local;
  out.poses.resize(clip.NumFrames());
  for (int f = 0; f < clip.NumFrames(); ++f) {
    EvaluateBvhFrame(clip, f, &local);
    Pose& pose = out.poses[f];
    for (int j = 0; j < kNumJoints; ++j) pose.local_rotations[j] = local.rotation[bvh_of[j]];
    pose.root_position = metres_per_unit * local.translation[bvh_of[kPelvis]];
  }
  return out;
}

}  // namespace aura
