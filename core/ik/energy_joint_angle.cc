#include "core/ik/energy_joint_angle.h"

#include <cmath>

#include "core/ik/so3.h"

namespace aura::ik {
namespace {

double AddRotationResiduals(const EnergyContext& ctx, int c, const JointAngleWeights* S,
                            const Pose& target, double lambda) {
  double total = 0;
  const Pose& pose = *ctx.pose[c];
  for (int j = 0; j < kNumJoints; ++j) {
    const Eigen::Vector3d theta =
        LogQuaternion(target.local_rotations[j].conjugate() * pose.local_rotations[j]);
    const Eigen::Vector3d r = S != nullptr ? Eigen::Vector3d((*S)[j] * theta) : theta;
    ctx.row->Clear();
    const int col = ctx.cols(c).rotation[j];
    if (ctx.with_jacobian() && col >= 0) {
      // d r / d delta_j = S Jr^-1; against omega_j = R_world_j delta_j: S Jr^-1 R_world_j^T.
      const Eigen::Matrix3d Jr_inv_w =
          RightJacobianInverse(theta) * ctx.kin[c]->joints.world_rotation[j].transpose();
      ctx.row->PushGeneral(col, S != nullptr ? Eigen::Matrix3d((*S)[j] * Jr_inv_w) : Jr_inv_w);
    }
    total += ctx.ne->Add(r, lambda, *ctx.row);
  }
  return total;
}

}  // namespace

JointAngleWeights MakeJointAngleWeights(const Skeleton& skeleton, double swing_beta,
                                        double twist_beta) {
  std::array<int, kNumJoints> first_child;
  first_child.fill(-1);
  for (int j = kNumJoints - 1; j >= 1; --j) first_child[kJointParents[j]] = j;
  const double s = std::sqrt(swing_beta), t = std::sqrt(twist_beta);
  JointAngleWeights S;
  for (int j = 0; j < kNumJoints; ++j) {
    Eigen::Vector3d axis = Eigen::Vector3d::Zero();
    if (j != kPelvis) {
      axis = first_child[j] >= 0 ? skeleton.RestOffset(first_child[j]) : skeleton.RestOffset(j);
    }
    if (axis.norm() == 0) {
      S[j] = s * Eigen::Matrix3d::Identity();
      continue;
    }
    axis.normalize();
    const Eigen::Matrix3d P = axis * axis.transpose();
    S[j] = s * (Eigen::Matrix3d::Identity() - P) + t * P;
  }
  return S;
}

double AddJointAngleEnergy(const EnergyContext& ctx,
                           const std::array<const JointAngleWeights*, 2>& weights,
                           const std::array<const Pose*, 2>& targets, double lambda) {
  if (lambda == 0) return 0;
  double total = 0;
  for (int c = 0; c < 2; ++c) total += AddRotationResiduals(ctx, c, weights[c], *targets[c], lambda);
  return total;
}

double AddSmoothnessEnergy(const EnergyContext& ctx, const std::array<const Pose*, 2>& previous,
                           double lambda) {
  if (lambda == 0) return 0;
  double total = 0;
  for (int c = 0; c < 2; ++c) {
    if (previous[c] == nullptr) continue;
    total += AddRotationResiduals(ctx, c, nullptr, *previous[c], lambda);
    ctx.row->Clear();
    const int col = ctx.cols(c).translation;
    if (ctx.with_jacobian() && col >= 0) ctx.row->PushIdentity(col, 1.0);
    total += ctx.ne->Add(ctx.pose[c]->root_position - previous[c]->root_position, lambda,
                         *ctx.row);
  }
  return total;
}

}  // namespace aura::ik
