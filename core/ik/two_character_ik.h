// Per-frame retargeting IK of two interacting characters (paper section 6, eq. 8): one
// Levenberg-Marquardt solve over q = (q_A, q_B) of
//   ls Es (eq. 9) + ld Ed (eq. 11) + lb Eb (eq. 12) + lg Eg (eq. 13) + lt Et (eq. 14)
//   + lv Ev (optional temporal smoothness),
// with analytic block-sparse Jacobians (point_jacobian.h) and a dense Cholesky of the
// 318 x 318 normal equations (lm_solver.h explains why not ceres::TinySolver).
//
// Model/workspace split: the two IkCharacters are borrowed immutable data (they must outlive
// this object); the object owns one IkWorkspace, so one TwoCharacterIk per stream/thread.
// Solve allocates nothing after construction (tests/ik/ik_no_alloc_test.cc proves it).
//
// Measured (Release, shared 2 cores at load ~9, so CPU time of the solving thread; synthetic
// 52-joint characters, 500 random interaction constraints, a 30-frame warm-started sequence,
// default options; `aura-micro-bench --benchmark_filter=Ik` times the same on the cast):
//   all joints, 318 unknowns:        ~5.3 ms/frame, 3 LM iterations; per iteration
//                                    linearisation ~0.8 ms + 318 x 318 Cholesky ~0.9 ms
//   fingers frozen, 138 unknowns:    ~2.1 ms/frame, 3 iterations; linearisation ~0.55 ms +
//                                    Cholesky ~0.09 ms
//   fingers frozen, 100 constraints: ~0.85 ms/frame.
// So ~1 ms at 500 constraints is not reached: with all joints the dense 318 x 318 Cholesky
// alone is ~0.9 ms per iteration; freeze joints with IkOptions::optimize_joint to trade
// finger fidelity for time. Single-threaded by design (one solver per stream).
#pragma once

#include <array>
#include <span>

#include <Eigen/Core>

#include "core/ik/direction_set.h"
#include "core/ik/energy_joint_angle.h"
#include "core/ik/ik_types.h"
#include "core/ik/ik_variables.h"
#include "core/ik/ik_workspace.h"

namespace aura::ik {

class TwoCharacterIk {
 public:
  // a, b: the target characters A (0) and B (1). options.optimize_* fix the variable layout.
  TwoCharacterIk(const IkCharacter& a, const IkCharacter& b, const IkOptions& options = {});

  // One frame. poses: in, the warm start (normally the previous frame's solution); out, the
  // solution. targets: per character (ik_types.h). previous: the previous frame's poses for
  // the smoothness term (used only when weights.smoothness > 0; may be null).
  // Invalid constraint indices return termination kInvalidInput and leave poses unchanged.
  IkSummary Solve(std::span<const InteractionConstraint> constraints,
                  const std::array<CharacterTargets, 2>& targets, std::array<Pose, 2>* poses,
                  const std::array<Pose, 2>* previous = nullptr);

  // Diagnostics and tests: the energies at `poses`; with_jacobian also assembles H and g
  // (normal_equations()) and, if a recorder is given, the dense weighted residuals/Jacobian.
  EnergyCosts Evaluate(std::span<const InteractionConstraint> constraints,
                       const std::array<CharacterTargets, 2>& targets,
                       const std::array<Pose, 2>& poses, const std::array<Pose, 2>* previous,
                       bool with_jacobian, JacobianRecorder* recorder = nullptr);
  const NormalEquations& normal_equations() const { return ws_.normal; }

  // Weights and LM settings may change between solves; the variable layout may not.
  void set_weights(const EnergyWeights& w) { options_.weights = w; }
  void set_lm_options(const LmOptions& lm) { options_.lm = lm; }
  const IkOptions& options() const { return options_; }
  const VariableLayout& layout() const { return layout_; }
  int num_parameters() const { return layout_.num_parameters; }
  const DirectionSet& direction_set(int c) const { return direction_sets_[c]; }

 private:
  struct Frame {
    std::span<const InteractionConstraint> constraints;
    const std::array<CharacterTargets, 2>* targets;
    const std::array<Pose, 2>* previous;
  };
  class LmProblem;

  // Adds all energies at (poses, kin) into ne; returns the total, per-energy in costs.
  double Accumulate(const Frame& frame, const std::array<Pose, 2>& poses,
                    const std::array<CharacterKinematics, 2>& kin, NormalEquations* ne,
                    bool with_jacobian, EnergyCosts* costs);

  std::array<IkCharacter, 2> characters_;
  IkOptions options_;
  VariableLayout layout_;
  std::array<DirectionSet, 2> direction_sets_;
  std::array<JointAngleWeights, 2> joint_angle_weights_;
  IkWorkspace ws_;
};

}  // namespace aura::ik
