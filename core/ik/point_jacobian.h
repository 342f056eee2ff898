// Analytic Jacobians of skinned points and frame axes under the increments of ik_variables.h.
//
// Derivation (world frame). With R_j <- R_j Exp(delta_j), every world rotation below j turns
// by Exp(R_world_j delta_j) about the world position p_j of joint j, so a point y rigidly
// attached to a joint k in j's subtree (ancestor-or-self j of k) moves by
//   d y / d delta_j = -[y - p_j]_x R_world_j,        d y / d delta_r = I (root translation).
// A blended point (LBS, paper eq. 1, or a barycentric point of an aura tet, eq. 7) is
// x = sum_m w_m T_{k_m} X_m (T = world_from_rest, X rest, sum w = 1), so by linearity
//   d x / d delta_j = -[c_j - s_j p_j]_x R_world_j,   c_j = sum_{m: j anc-or-self k_m} w_m y_m,
//                                                     s_j = sum_{m: ...} w_m,
// and d x / d delta_r = (sum_m w_m) I. A frame axis a = R_world_k u (a direction) has
//   d a / d delta_j = -[a]_x R_world_j for j ancestor-or-self of k, and no translation part.
// Only joints on the influences' chains appear: the Jacobian row is sparse. The rows are
// written against world increments omega_j = R_world_j delta_j, i.e. without the trailing
// R_world_j (blocks a [l]_x; see normal_equations.h, which applies R_world_j once).
#pragma once

#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/ik/ik_variables.h"
#include "core/ik/interaction_moments.h"
#include "core/ik/normal_equations.h"
#include "core/skeleton/skeleton.h"

namespace aura::ik {

// Forward kinematics and skinning transforms of one character at its current pose.
struct CharacterKinematics {
  JointTransforms joints;
  SkinningTransforms world_from_rest;
  void Update(const Skeleton& skeleton, const Pose& pose);  // allocation-free
};

// The influences of a blended point, one per joint: (joint, sum w, sum w X) over the
// point's (joint, weight w, rest point X) terms on that joint. A view into its storage.
struct PointInfluences {
  int size = 0;
  const int* joint = nullptr;
  const double* weight = nullptr;
  const Eigen::Vector3d* weighted_rest = nullptr;  // rest frame, metres
  // World position under `kin`.
  Eigen::Vector3d Position(const CharacterKinematics& kin) const;
};

// A point blended from up to 16 (joint, weight, rest point) influences; influences on the same
// joint are merged as (sum w, sum w X).
struct BlendedPoint {
  static constexpr int kMaxJoints = 16;
  int size = 0;
  std::array<int, kMaxJoints> joint;
  std::array<double, kMaxJoints> weight;               // sum of w over merged influences
  std::array<Eigen::Vector3d, kMaxJoints> weighted_rest;  // sum of w X, rest frame, metres

  void Clear() { size = 0; }
  void Add(int j, double w, const Eigen::Vector3d& rest);
  PointInfluences view() const { return {size, joint.data(), weight.data(), weighted_rest.data()}; }
  Eigen::Vector3d Position(const CharacterKinematics& kin) const { return view().Position(kin); }
};

// Per-joint scratch for the chain walks, reused across points (no allocation).
class PointJacobian {
 public:
  // Pushes scale * d x / d delta of `point` into `row` (rotation blocks of active joints and
  // the root translation block). Returns the world position of the point. With `rigid`:
  // also reports the point's rigid chain (interaction_moments.h) and flags the blocks on it
  // (and the translation) as rigid in `row`.
  Eigen::Vector3d AppendPoint(const PointInfluences& point, const CharacterKinematics& kin,
                              const CharacterColumns& cols, double scale, SparseRow3* row,
                              RigidChain* rigid = nullptr);
  // Pushes scale * d a / d delta of the axis a = R_world(frame_joint) u (given as `axis`).
  static void AppendAxis(int frame_joint, const Eigen::Vector3d& axis,
                         const CharacterKinematics& kin, const CharacterColumns& cols,
                         double scale, SparseRow3* row);

 private:
  std::array<Eigen::Vector3d, kNumJoints> c_;
  std::array<double, kNumJoints> s_;
  std::array<int, kNumJoints> count_;  // influences whose chain holds the joint
  std::array<int, kNumJoints> touched_;
  std::array<bool, kNumJoints> is_touched_{};
};

}  // namespace aura::ik
