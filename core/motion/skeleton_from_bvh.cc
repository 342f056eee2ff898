#include "core/motion/skeleton_from_bvh.h"

#include <algorithm>

#include "core/motion/bone_direction_retarget.h"
#include "core/motion/bvh_pose.h"

namespace aura {
namespace {

bool IsAncestor(int ancestor, int joint) {
  for (int j = joint; j >= 0; j = kJointParents[j]) {
    if (j == ancestor) return true;
  }
  return false;
}

}  // namespace

absl::StatusOr<Skeleton> EstimateSkeletonFromBvh(const BvhClip& clip, const BvhJointMapping& source,
                                                 double scale, const Skeleton& template_skeleton) {
  if (!(scale > 0)) return absl::InvalidArgumentError("scale must be positive");
  RetargetOptions options;
  options.source_scale = scale;
  // The rest alignments depend only on rest directions, so the template serves as target.
  absl::StatusOr<BoneDirectionRetargeter> retargeter =
      BoneDirectionRetargeter::Create(clip, source, template_skeleton, options);
  if (!retargeter.ok()) return retargeter.status();

  BvhLocalPose local;
  BvhWorldPose rest;
  BvhRestPose(clip, &local);
  BvhForwardKinematics(clip, local, &rest);
  const double floor = BvhLowestHeight(clip, rest);
  const Eigen::Vector3d origin(rest.position[source.source_joint[kPelvis]].x(), floor,
                               rest.position[source.source_joint[kPelvis]].z());
  Skeleton out;
  auto source_position = [&](int j) -> Eigen::Vector3d {
    return scale * (rest.position[source.source_joint[j]] - origin);
  };
  const double template_head =
      template_skeleton.HeadJointHeight() - template_skeleton.rest_positions.col(1).minCoeff();
  const double ratio = template_head > 0 ? source_position(kHead).y() / template_head : 1.0;

  for (int j = 0; j < kNumJoints; ++j) {
    if (source.source_joint[j] >= 0) {
      out.rest_positions.row(j) = source_position(j).transpose();
      continue;
    }
    int a = kJointParents[j];  // j > 0: the pelvis is always mapped
    while (source.source_joint[a] < 0) a = kJointParents[a];
    const int aim = retargeter->aim(a);
    if (aim >= 0 && IsAncestor(j, aim)) {
      // Template length fraction of a -> j along the chain a -> aim.
      double to_j = 0, total = 0;
      for (int k = aim; k != a; k = kJointParents[k]) {
        const double len = template_skeleton.BoneLength(k);
        total += len;
        if (IsAncestor(k, j)) to_j += len;
      }
      const double t = total > 0 ? to_j / total : 0.5;
      out.rest_positions.row(j) =
          (1 - t) * source_position(a).transpose() + t * source_position(aim).transpose();
    } else {
      const Eigen::Vector3d offset =
          retargeter->rest_alignment(a) * template_skeleton.RestOffset(j) * ratio;
      out.rest_positions.row(j) = out.rest_positions.row(kJointParents[j]) + offset.transpose();
    }
  }
  return out;
}

}  // namespace aura
