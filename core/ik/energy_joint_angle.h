// Et, joint angles (paper eq. 14):  Et = sum_j |S_j theta_j|^2,  theta_j = Log(R-hat_j^T R_j)
// (rotation vector, radians, in joint j's own frame), R local rotations. S_j = sqrt(beta):
//   S_j = sqrt(beta_swing) (I - a a^T) + sqrt(beta_twist) a a^T,
// a = the unit bone axis that j's rotation twists (rest offset of j's first child; for a leaf
// joint its own bone; none for the root, which is isotropic). A larger twist beta prevents
// candy-wrapper twists. With R_j <- R_j Exp(delta_j) the Jacobian is S_j Jr^-1(theta_j)
// (so3.h), in joint j's own column only.
// Ev, temporal smoothness (optional; the paper's future work): the same residual with S = I
// toward the previous frame's rotations, plus |r0 - r0_prev|^2 for the root translation.
#pragma once

#include <array>

#include <Eigen/Core>

#include "core/ik/energy_context.h"

namespace aura::ik {

using JointAngleWeights = std::array<Eigen::Matrix3d, kNumJoints>;  // S_j per joint

JointAngleWeights MakeJointAngleWeights(const Skeleton& skeleton, double swing_beta,
                                        double twist_beta);

// Adds lambda * sum_j |S_j Log(target_j^T R_j)|^2 over both characters; returns it.
double AddJointAngleEnergy(const EnergyContext& ctx,
                           const std::array<const JointAngleWeights*, 2>& weights,
                           const std::array<const Pose*, 2>& targets, double lambda);

// Adds lambda * (sum_j |Log(prev_j^T R_j)|^2 + |r0 - r0_prev|^2) over both; returns it.
double AddSmoothnessEnergy(const EnergyContext& ctx, const std::array<const Pose*, 2>& previous,
                           double lambda);

}  // namespace aura::ik
