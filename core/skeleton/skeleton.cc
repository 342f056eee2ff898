#include "core/skeleton/skeleton.h"

namespace aura {

Eigen::Vector3d Skeleton::RestOffset(int joint) const {
  const int parent = kJointParents[joint];
  if (parent < 0) return Eigen::Vector3d::Zero();
  return (rest_positions.row(joint) - rest_positions.row(parent)).transpose();
}

double Skeleton::BoneLength(int joint) const { return RestOffset(joint).norm(); }

std::array<double, kNumJoints> Skeleton::BoneLengths() const {
  std::array<double, kNumJoints> lengths{};
  for (int j = 0; j < kNumJoints; ++j) lengths[j] = BoneLength(j);
  return lengths;
}

Skeleton WithBoneLengths(const Skeleton& shape, const std::array<double, kNumJoints>& lengths) {
  Skeleton s = shape;
  for (int j = 1; j < kNumJoints; ++j) {
    const Eigen::Vector3d offset = shape.RestOffset(j);
    const double n = offset.norm();
    const Eigen::Vector3d bone = n > 0 ? Eigen::Vector3d(offset / n * lengths[j])
                                       : Eigen::Vector3d::Zero();
    s.rest_positions.row(j) = s.rest_positions.row(kJointParents[j]) + bone.transpose();
  }
  s.rest_positions.col(1).array() +=
      shape.rest_positions.col(1).minCoeff() - s.rest_positions.col(1).minCoeff();
  return s;
}

Pose Pose::Rest(const Skeleton& skeleton) {
  Pose pose;
  pose.root_position = skeleton.rest_positions.row(kPelvis).transpose();
  return pose;
}

void ForwardKinematics(const Skeleton& skeleton, const Pose& pose, JointTransforms* out) {
  out->world_rotation[kPelvis] = pose.local_rotations[kPelvis].toRotationMatrix();
  out->world_position[kPelvis] = pose.root_position;
  for (int j = 1; j < kNumJoints; ++j) {
    const int p = kJointParents[j];
    out->world_rotation[j].noalias() =
        out->world_rotation[p] * pose.local_rotations[j].toRotationMatrix();
    out->world_position[j].noalias() =
        out->world_position[p] + out->world_rotation[p] * skeleton.RestOffset(j);
  }
}

void ComputeSkinningTransforms(const Skeleton& skeleton, const JointTransforms& joints,
                               SkinningTransforms* out) {
  for (int j = 0; j < kNumJoints; ++j) {
    Eigen::Affine3d& m = (*out)[j];
    m.linear() = joints.world_rotation[j];
    m.translation() = joints.world_position[j] -
                      joints.world_rotation[j] * skeleton.rest_positions.row(j).transpose();
  }
}

}  // namespace aura
