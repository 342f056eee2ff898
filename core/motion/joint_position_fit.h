// Fitting the canonical skeleton to joint positions (Kinect v2, Azure Kinect, ...) per frame.
//
// Unknowns q = (root position, rotation of every "active" joint: a strict ancestor of some
// observed joint; the rest keep the identity, nothing observes them). Per frame we minimise
//   E(q) = sum_i |p_{c_i}(q) - x_i|^2 + w^2 sum_a |log(R_a_prev^T R_a)|^2
// over observed rig joints i (canonical joint c_i, NaN rows skipped), p from forward
// kinematics (skeleton.h), with the engine's Levenberg-Marquardt loop (core/ik/lm_solver.h)
// on the dense J^T J, warm-started from the previous frame's solution.
// The second term is a weak prior toward the previous frame: it decides what the
// positions cannot (the twist of a straight limb, a forearm's roll without hand points) and
// is second order elsewhere (w = 0.01 m/rad: 1 rad of deviation costs as much as 1 cm).
// Updates are R_a <- R_a exp([delta_a]) in the joint's local frame, so the Jacobian column of
// delta_a,k for joint point p is (W_a e_k) x (p - p_a), W_a the joint's world rotation.
//
// The first frame (and the one after Reset) starts from a direct guess: the root rotation from
// a Kabsch fit of the observed torso joints to the rest torso, then each active joint turned so
// that its bone points at its first observed descendant; LM then refines with more iterations,
// the prior re-anchored at every accepted iterate (pure damping: no bias toward the guess).
// No joint limits: the capture is trusted to be human.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "absl/status/statusor.h"
#include "core/ik/lm_solver.h"
#include "core/motion/capture_layouts.h"
#include "core/motion/skeleton_from_positions.h"
#include "core/skeleton/skeleton.h"

namespace aura {

struct PositionFitOptions {
  int max_iterations = 10;          // LM iterations per warm-started frame
  int first_frame_iterations = 60;  // after a cold start
  double prior_weight = 0.01;       // w above, metres per radian
  double step_tolerance = 1e-9;     // stop when |delta| (mixed units) falls below this
};

struct PositionFitReport {
  int iterations = 0;
  int observed = 0;          // rig joints used this frame
  double rms_error_m = 0.0;  // RMS of |p_c - x| over the observed joints after the fit
};

class JointPositionFitter {
 public:
  // skeleton: metres, e.g. from EstimateSkeletonFromPositions. INVALID_ARGUMENT for a layout
  // that observes no canonical joint or options out of range.
  static absl::StatusOr<JointPositionFitter> Create(const PositionLayout& layout,
                                                    const Skeleton& skeleton,
                                                    const PositionFitOptions& options);

  // Fits `positions` (layout size x 3, metres, NaN rows unobserved); `pose` receives the result
  // and is remembered for the next frame. Allocation-free after the first call. A frame with
  // fewer than 3 observed joints leaves the previous pose unchanged (report.observed < 3).
  PositionFitReport Fit(const JointPositionFrame& positions, Pose* pose);

  // Forget the previous frame: the next Fit starts cold (e.g. after the tracker lost the body).
  void Reset() { warm_ = false; }

 private:
  class LmProblem;  // Fit's state in the Problem concept of lm_solver.h
  // The normal equations H = J^T J (n x n) and g = J^T r (n) of one linearisation.
  struct DenseNormalEquations {
    Eigen::MatrixXd H;
    Eigen::VectorXd g;
  };

  JointPositionFitter() = default;
  void ColdStart(const JointPositionFrame& x);
  // Fills r_ (and J_) at `pose` against `x`; returns |r|^2. Leaves fk_ at `pose`.
  double Residuals(const Pose& pose, const JointPositionFrame& x, bool with_jacobian);
  // pose <- pose (+) delta: root translation, then R_a <- R_a exp([delta_a]).
  void ApplyStep(const Eigen::VectorXd& delta, Pose* pose) const;

  Skeleton skeleton_;
  PositionFitOptions options_;
  std::vector<int> rig_canonical_;        // per rig joint, -1 unused
  std::vector<int> active_;               // active joints, canonical order
  std::array<int, kNumJoints> column_{};  // first unknown of each active joint, -1 if none
  bool warm_ = false;
  // Work buffers, sized once by Create: Fit allocates nothing.
  Pose pose_, previous_, trial_;
  JointTransforms fk_;
  Eigen::MatrixXd J_;
  Eigen::VectorXd r_;
  DenseNormalEquations normal_;
  ik::LmWorkspace lm_;
};

}  // namespace aura
