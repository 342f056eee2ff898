#include "core/motion/bvh_pose.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

namespace aura {

Eigen::Quaterniond BvhJointRotation(const BvhJoint& joint, const double* values) {
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  constexpr double kRadPerDeg = std::numbers::pi / 180.0;
  for (size_t c = 0; c < joint.channels.size(); ++c) {
    const BvhChannel ch = joint.channels[c];
    if (!IsRotationChannel(ch)) continue;
    const int axis = static_cast<int>(ch) - static_cast<int>(BvhChannel::kXrotation);
    q = q *
        Eigen::Quaterniond(Eigen::AngleAxisd(values[c] * kRadPerDeg, Eigen::Vector3d::Unit(axis)));
  }
  return q.normalized();
}

void BvhRestPose(const BvhClip& clip, BvhLocalPose* out) {
  const size_t n = clip.joints.size();
  out->rotation.assign(n, Eigen::Quaterniond::Identity());
  out->translation.resize(n);
  for (size_t j = 0; j < n; ++j) out->translation[j] = clip.joints[j].offset;
}

void EvaluateBvhFrame(const BvhClip& clip, int frame, BvhLocalPose* out) {
  assert(frame >= 0 && frame < clip.NumFrames());
  const size_t n = clip.joints.size();
  out->rotation.resize(n);
  out->translation.resize(n);
  // One frame's values are a row of a column-major matrix: copy them to a small stack
  // buffer per joint so BvhJointRotation reads contiguous values.
  double values[6];
  for (size_t j = 0; j < n; ++j) {
    const BvhJoint& joint = clip.joints[j];
    Eigen::Vector3d t = joint.offset;
    for (size_t c = 0; c < joint.channels.size(); ++c) {
      values[c] = clip.frames(frame, joint.first_channel + static_cast<int>(c));
      if (!IsRotationChannel(joint.channels[c]))
        t[static_cast<int>(joint.channels[c])] += values[c];
    }
    out->rotation[j] = BvhJointRotation(joint, values);
    out->translation[j] = t;
  }
}

void BvhForwardKinematics(const BvhClip& clip, const BvhLocalPose& local, BvhWorldPose* out) {
  const size_t n = clip.joints.size();
  out->rotation.resize(n);
  out->position.resize(n);
  for (size_t j = 0; j < n; ++j) {
    const int p = clip.joints[j].parent;
    const Eigen::Matrix3d r = local.rotation[j].toRotationMatrix();
    if (p < 0) {
      out->rotation[j] = r;
      out->position[j] = local.translation[j];
    } else {
      out->rotation[j].noalias() = out->rotation[p] * r;
      out->position[j].noalias() = out->position[p] + out->rotation[p] * local.translation[j];
    }
  }
}

Eigen::Vector3d BvhEndSitePosition(const BvhClip& clip, const BvhWorldPose& world, int joint) {
  const BvhJoint& j = clip.joints[joint];
  if (!j.has_end_site) return world.position[joint];
  return world.position[joint] + world.rotation[joint] * j.end_site;
}

double BvhLowestHeight(const BvhClip& clip, const BvhWorldPose& world) {
  double lowest = world.position[0].y();
  for (size_t j = 0; j < clip.joints.size(); ++j) {
    lowest = std::min({lowest, world.position[j].y(),
                       BvhEndSitePosition(clip, world, static_cast<int>(j)).y()});
  }
  return lowest;
}

}  // namespace aura
