#include "core/ik/point_jacobian.h"


namespace aura::ik {

void CharacterKinematics::Update(const Skeleton& skeleton, const Pose& pose) {
  ForwardKinematics(skeleton, pose, &joints);
  ComputeSkinningTransforms(skeleton, joints, &world_from_rest);
}

void BlendedPoint::Add(int j, double w, const Eigen::Vector3d& rest) {
  if (w == 0) return;
  for (int i = 0; i < size; ++i) {
    if (joint[i] == j) {
      weight[i] += w;
      weighted_rest[i] += w * rest;
      return;
    }
  }
  joint[size] = j;
  weight[size] = w;
  weighted_rest[size] = w * rest;
  ++size;
}

Eigen::Vector3d PointInfluences::Position(const CharacterKinematics& kin) const {
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  for (int i = 0; i < size; ++i) {
    const Eigen::Affine3d& T = kin.world_from_rest[joint[i]];
    x.noalias() += T.linear() * weighted_rest[i];
    x += weight[i] * T.translation();
  }
  return x;
}

Eigen::Vector3d PointJacobian::AppendPoint(const PointInfluences& point,
                                           const CharacterKinematics& kin,
                                           const CharacterColumns& cols, double scale,
                                           SparseRow3* row, RigidChain* rigid) {
  int num_touched = 0;
  double total_weight = 0;
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  for (int i = 0; i < point.size; ++i) {
    const Eigen::Affine3d& T = kin.world_from_rest[point.joint[i]];
    const double w = point.weight[i];
    const Eigen::Vector3d y = T.linear() * point.weighted_rest[i] + w * T.translation();
    x += y;
    total_weight += w;
    for (int j = point.joint[i]; j >= 0; j = kJointParents[j]) {
      if (!is_touched_[j]) {
        is_touched_[j] = true;
        touched_[num_touched++] = j;
        c_[j].setZero();
        s_[j] = 0;
        count_[j] = 0;
      }
      c_[j] += y;
      s_[j] += w;
      ++count_[j];
    }
  }
  // The rigid chain: the joints on every influence's chain (the lca and its ancestors).
  if (rigid != nullptr) {
    rigid->lca = -1;
    rigid->point = x;
    rigid->weight_sum = total_weight;
    if (point.size > 0) {
      int j = point.joint[0];
      while (count_[j] != point.size) j = kJointParents[j];
      rigid->lca = j;
    }
  }
  for (int t = 0; t < num_touched; ++t) {
    const int j = touched_[t];
    is_touched_[j] = false;
    if (cols.rotation[j] < 0) continue;
    const bool on_rigid_chain = rigid != nullptr && count_[j] == point.size;
    row->PushSkew(cols.rotation[j], -scale, c_[j] - s_[j] * kin.joints.world_position[j],
                  on_rigid_chain);
  }
  if (cols.translation >= 0) {
    row->PushIdentity(cols.translation, scale * total_weight, rigid != nullptr);
  }
  return x;
}

void PointJacobian::AppendAxis(int frame_joint, const Eigen::Vector3d& axis,
                               const CharacterKinematics& kin, const CharacterColumns& cols,
                               double scale, SparseRow3* row) {
  (void)kin;  // world-frame increments: the block does not depend on R_world_j
  for (int j = frame_joint; j >= 0; j = kJointParents[j]) {
    if (cols.rotation[j] >= 0) row->PushSkew(cols.rotation[j], -scale, axis);
  }
}

}  // namespace aura::ik
