#include "core/motion/bone_direction_retarget.h"

#include <algorithm>
#include <span>

#include "absl/strings/str_cat.h"

namespace aura {
namespace {

// Children that define a joint's bone direction, most telling first. The pelvis points up the
// spine (the hips then follow its twist), the upper chest up the neck, the wrist along the
// middle finger (else another finger); the thumb never defines the hand.
std::span<const int> PreferredChildren(int joint) {
  static const std::array<std::vector<int>, kNumJoints> table = [] {
    std::array<std::vector<int>, kNumJoints> t;
    for (int j = 1; j < kNumJoints; ++j) t[kJointParents[j]].push_back(j);
    t[kPelvis] = {kSpine1};
    t[kSpine3] = {kNeck};
    t[kLeftWrist] = {kLeftMiddle1, kLeftIndex1, kLeftRing1, kLeftPinky1};
    t[kRightWrist] = {kRightMiddle1, kRightIndex1, kRightRing1, kRightPinky1};
    return t;
  }();
  return table[joint];
}

Eigen::Vector3d Rest(const Skeleton& s, int j) { return s.rest_positions.row(j).transpose(); }

constexpr double kMinBone = 1e-9;  // relative to the skeleton's size

}  // namespace

absl::StatusOr<double> SourceScale(const BvhClip& clip, const BvhJointMapping& source,
                                   const RetargetOptions& options) {
  if (options.source_scale > 0) return options.source_scale;
  if (options.source_height_m > 0) {
    const double stature = SourceRestStature(clip, source);
    if (!(stature > 0)) return absl::InvalidArgumentError("source skeleton has no height");
    return options.source_height_m / stature;
  }
  return absl::InvalidArgumentError(
      "set the source scale (metres per file unit) or the actor's height in metres");
}

absl::StatusOr<BoneDirectionRetargeter> BoneDirectionRetargeter::Create(
    const BvhClip& clip, const BvhJointMapping& source, const Skeleton& target,
    const RetargetOptions& options) {
  absl::StatusOr<double> scale = SourceScale(clip, source, options);
  if (!scale.ok()) return scale.status();
  BoneDirectionRetargeter r;
  r.rig_.joints = clip.joints;
  r.rig_.frame_time_s = clip.frame_time_s;
  r.source_ = source.source_joint;
  r.scale_ = *scale;
  if (r.source_[kPelvis] < 0) return absl::InvalidArgumentError("pelvis is not mapped");

  BvhLocalPose local;
  BvhWorldPose rest;
  BvhRestPose(r.rig_, &local);
  BvhForwardKinematics(r.rig_, local, &rest);
  double extent = 0, floor = rest.position[0].y();
  for (size_t j = 0; j < clip.joints.size(); ++j) {
    extent = std::max(extent, (rest.position[j] - rest.position[0]).norm());
    floor = std::min(
        {floor, rest.position[j].y(), BvhEndSitePosition(r.rig_, rest, static_cast<int>(j)).y()});
  }
  const double target_extent =
      (target.rest_positions.rowwise() - target.rest_positions.row(0)).rowwise().norm().maxCoeff();

  for (int j = 0; j < kNumJoints; ++j) {
    r.aim_[j] = -1;
    r.alignment_[j] = j == 0 ? Eigen::Quaterniond::Identity() : r.alignment_[kJointParents[j]];
    r.canonical_direction_[j] = Eigen::Vector3d::Zero();
    const int s = r.source_[j];
    if (s < 0) continue;
    const std::span<const int> preferred = PreferredChildren(j);
    int aim = -1;
    for (int c : preferred) {
      for (int k = c; aim < 0 && k >= 0;) {
        if (r.source_[k] >= 0) aim = k;
        const std::span<const int> next = PreferredChildren(k);
        k = next.empty() ? -1 : next[0];
      }
      if (aim >= 0) break;
    }
    Eigen::Vector3d d_c, d_s0;
    if (aim >= 0) {
      d_c = Rest(target, aim) - Rest(target, j);
      d_s0 = rest.position[r.source_[aim]] - rest.position[s];
    } else if (!preferred.empty() && clip.joints[s].has_end_site) {
      aim = kEndSite;
      d_c = Rest(target, preferred[0]) - Rest(target, j);
      d_s0 = BvhEndSitePosition(r.rig_, rest, s) - rest.position[s];
    }
    // A zero-length bone on either side has no direction: treat the joint as a leaf.
    if (aim == -1 || d_c.norm() <= kMinBone * target_extent || d_s0.norm() <= kMinBone * extent) {
      continue;
    }
    r.aim_[j] = aim;
    r.canonical_direction_[j] = d_c.normalized();
    r.alignment_[j] = Eigen::Quaterniond::FromTwoVectors(d_c, d_s0).normalized();
  }
  if (options.match_root_height) {
    r.root_lift_m_ = target.rest_positions(kPelvis, 1) -
                     r.scale_ * (rest.position[r.source_[kPelvis]].y() - floor);
  }
  return r;
}

void BoneDirectionRetargeter::Retarget(const BvhLocalPose& local, BvhWorldPose* world,
                                       Pose* out) const {
  BvhForwardKinematics(rig_, local, world);
  std::array<Eigen::Quaterniond, kNumJoints> world_rotation;
  for (int j = 0; j < kNumJoints; ++j) {
    const int p = kJointParents[j];
    const Eigen::Quaterniond parent = p < 0 ? Eigen::Quaterniond::Identity() : world_rotation[p];
    const int s = source_[j];
    if (s < 0) {
      world_rotation[j] = parent;  // identity local rotation
    } else {
      const Eigen::Quaterniond q(world->rotation[s]);
      Eigen::Quaterniond w = q * alignment_[j];
      if (aim_[j] != -1) {
        const Eigen::Vector3d tip = aim_[j] == kEndSite ? BvhEndSitePosition(rig_, *world, s)
                                                        : world->position[source_[aim_[j]]];
        const Eigen::Vector3d d_s = tip - world->position[s];
        if (d_s.squaredNorm() > 0) {
          w = Eigen::Quaterniond::FromTwoVectors(w * canonical_direction_[j], d_s) * w;
        }
      }
      world_rotation[j] = w.normalized();
    }
    out->local_rotations[j] = (parent.conjugate() * world_rotation[j]).normalized();
  }
  out->root_position = scale_ * world->position[source_[kPelvis]];
  out->root_position.y() += root_lift_m_;
}

absl::StatusOr<RetargetedMotion> RetargetClip(const BvhClip& clip, const BvhJointMapping& source,
                                              const Skeleton& target,
                                              const RetargetOptions& options) {
  absl::StatusOr<BoneDirectionRetargeter> retargeter =
      BoneDirectionRetargeter::Create(clip, source, target, options);
  if (!retargeter.ok()) return retargeter.status();
  RetargetedMotion motion;
  motion.scale = retargeter->scale();
  motion.frame_time_s = clip.frame_time_s;
  motion.poses.resize(clip.NumFrames());
  BvhLocalPose local;
  BvhWorldPose world;
  for (int f = 0; f < clip.NumFrames(); ++f) {
    EvaluateBvhFrame(clip, f, &local);
    retargeter->Retarget(local, &world, &motion.poses[f]);
  }
  return motion;
}

}  // namespace aura
