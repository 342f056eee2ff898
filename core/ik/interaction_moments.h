// The Gauss-Newton blocks of Es (paper eq. 9) between rigid joints, summed by moments.
//
// A blended point x = sum_m w_m T_{k_m} X_m (point_jacobian.h) has, for every joint j that is
// an ancestor-or-self of ALL its influences k_m (the chain from their lowest common ancestor,
// "lca", to the root), the same lever: l_j = x - W p_j (W = sum w_m, p_j the joint's world
// position). Call those joints the point's rigid chain. For two such joints a, b of one
// character the H block of a residual is
//   w [l_a]^T [l_b] = w ((l_a . l_b) I - l_b l_a^T) = w (tr(M) I - M),   M = l_b l_a^T,
// and summed over the constraints whose point on that character has the same lca,
//   sum w l_b l_a^T = S2 - S1 p_a^T - p_b S1^T + S0 p_b p_a^T,
//   S2 = sum w x x^T, S1 = sum w W x, S0 = sum w W^2,
// so it costs O(1) per (a, b) instead of O(#constraints). The same holds for the pairs of a
// rigid joint of one character with one of the other (moments over the constraints with the
// same pair of lcas) and for the root translations (block W I). The rest of each row (the
// joints below the lca, whose levers are partial sums) goes through NormalEquations::Add, with
// the rigid blocks flagged so that Add leaves their mutual products to this class.
//
// Why: a close embrace gives hundreds of constraints a frame, each with ~20 blocks (~200 block pairs
// per residual, most of them rigid-rigid); this cuts the Es linearisation several-fold.
// tests/ik/ik_jacobian_test.cc checks the assembled H against the dense J^T J.
//
// Allocation-free after construction. Blocks are written against world-frame increments,
// like Add's (NormalEquations::Finish maps them to the solver's).
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "core/ik/ik_variables.h"
#include "core/ik/normal_equations.h"
#include "core/skeleton/skeleton.h"

namespace aura::ik {

// The rigid part of one blended point: lca as above, its world position and weight sum.
struct RigidChain {
  int lca = -1;  // -1: no influences (nothing to add)
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  double weight_sum = 0;
};

class InteractionMoments {
 public:
  InteractionMoments();

  void Begin();  // forgets all moments
  // One residual of weight w whose point on character c has rigid chain chains[c].
  void Add(double w, const std::array<RigidChain, 2>& chains);
  // H += every rigid-rigid block of the residuals added since Begin (lower triangle), at
  // the joint positions of `joints` (world frame; the kinematics the levers were built at).
  void Emit(const VariableLayout& layout, const std::array<const JointTransforms*, 2>& joints,
            NormalEquations* ne) const;

 private:
  struct SameBucket {  // points on one character with one lca
    Eigen::Matrix3d S2;
    Eigen::Vector3d S1;
    double S0;
  };
  struct CrossBucket {  // residuals with lca0 on character 0 and lca1 on character 1
    int lca0, lca1;
    Eigen::Matrix3d S;  // sum w x0 x1^T
    Eigen::Vector3d A;  // sum w W1 x0
    Eigen::Vector3d B;  // sum w W0 x1
    double C;           // sum w W0 W1
  };
  std::array<std::array<SameBucket, kNumJoints>, 2> same_;
  std::array<std::array<bool, kNumJoints>, 2> same_used_{};
  std::vector<CrossBucket> cross_;                       // used buckets, capacity 52^2
  std::array<int, kNumJoints * kNumJoints> cross_index_;  // lca0 * 52 + lca1 -> cross_ or -1
};

}  // namespace aura::ik
