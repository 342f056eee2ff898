#include "core/ik/direction_set.h"

namespace aura::ik {

DirectionSet MakeDirectionSet(const Skeleton& skeleton, const DirectionOptions& options) {
  DirectionSet set;
  for (int c = 1; c < kNumJoints; ++c) {
    DirectionEntry& e = set.entries[c - 1];
    e.frame_joint = kJointParents[c];
    const Eigen::Vector3d offset = skeleton.RestOffset(c);
    const double length = offset.norm();
    e.local = length > 0 ? Eigen::Vector3d(offset / length) : Eigen::Vector3d::Zero();
    e.alpha = options.bone_alpha[c];
  }
  set.entries[kNumBoneDirections] = {kPelvis, Eigen::Vector3d::UnitX(), options.root_axis_alpha};
  set.entries[kNumBoneDirections + 1] = {kPelvis, Eigen::Vector3d::UnitY(),
                                         options.root_axis_alpha};
  set.size = kNumBoneDirections + 2;
  for (int i = 0; i < options.num_effectors && i < kMaxEffectors; ++i) {
    const EffectorAxis& a = options.effectors[i];
    set.entries[set.size++] = {a.joint, a.local_axis.normalized(), a.alpha};
  }
  return set;
}

void ComputeDirections(const DirectionSet& set, const JointTransforms& joints,
                       DirectionTargets* out) {
  for (int i = 0; i < set.size; ++i) {
    const DirectionEntry& e = set.entries[i];
    out->d[i].noalias() = joints.world_rotation[e.frame_joint] * e.local;
  }
}

DirectionTargets DirectionTargetsFromPose(const Skeleton& source, const Pose& source_pose,
                                          const DirectionOptions& options) {
  JointTransforms joints;
  ForwardKinematics(source, source_pose, &joints);
  DirectionTargets targets;
  ComputeDirections(MakeDirectionSet(source, options), joints, &targets);
  return targets;
}

}  // namespace aura::ik
