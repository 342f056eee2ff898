#include "core/ik/two_character_ik.h"

#include "core/ik/energy_direction.h"
#include "core/ik/energy_interaction.h"
#include "core/ik/energy_position.h"
#include "core/ik/lm_solver.h"

namespace aura::ik {

// Adapts the solver's state (ws_.pose, ws_.kin) to the Problem concept of lm_solver.h.
class TwoCharacterIk::LmProblem {
 public:
  // initial: receives the energies of the first linearisation (the warm start).
  LmProblem(TwoCharacterIk* ik, const Frame& frame, EnergyCosts* initial)
      : ik_(ik), frame_(frame), initial_(initial) {}

  double Linearize(NormalEquations* ne) {
    IkWorkspace& ws = ik_->ws_;
    for (int c = 0; c < 2; ++c) ws.kin[c].Update(ik_->characters_[c].skeleton, ws.pose[c]);
    const double cost = ik_->Accumulate(frame_, ws.pose, ws.kin, ne, true, &ws.energies);
    if (initial_ != nullptr) {
      *initial_ = ws.energies;
      initial_ = nullptr;
    }
    return cost;
  }
  double TrialCost(const Eigen::VectorXd& delta) {
    IkWorkspace& ws = ik_->ws_;
    ws.trial_pose = ws.pose;
    ApplyIncrement(ik_->layout_, delta, &ws.trial_pose);
    for (int c = 0; c < 2; ++c) {
      ws.trial_kin[c].Update(ik_->characters_[c].skeleton, ws.trial_pose[c]);
    }
    return ik_->Accumulate(frame_, ws.trial_pose, ws.trial_kin, &ws.trial_normal, false,
                           &ws.trial_energies);
  }
  void AcceptTrial() {
    IkWorkspace& ws = ik_->ws_;
    ws.pose = ws.trial_pose;
    ws.kin = ws.trial_kin;
    ws.energies = ws.trial_energies;
  }

 private:
  TwoCharacterIk* ik_;
  Frame frame_;
  EnergyCosts* initial_;
};

TwoCharacterIk::TwoCharacterIk(const IkCharacter& a, const IkCharacter& b,
                               const IkOptions& options)
    : characters_{a, b},
      options_(options),
      layout_(MakeVariableLayout(options.optimize_joint, options.optimize_root_translation)),
      direction_sets_{MakeDirectionSet(a.skeleton, options.directions),
                      MakeDirectionSet(b.skeleton, options.directions)},
      joint_angle_weights_{
          MakeJointAngleWeights(a.skeleton, options.swing_beta, options.twist_beta),
          MakeJointAngleWeights(b.skeleton, options.swing_beta, options.twist_beta)},
      ws_(layout_.num_parameters) {}

double TwoCharacterIk::Accumulate(const Frame& frame, const std::array<Pose, 2>& poses,
                                  const std::array<CharacterKinematics, 2>& kin,
                                  NormalEquations* ne, bool with_jacobian, EnergyCosts* costs) {
  const EnergyContext ctx{{&characters_[0], &characters_[1]},
                          &layout_,
                          {&kin[0], &kin[1]},
                          {&poses[0], &poses[1]},
                          ne,
                          &ws_.point_jacobian,
                          &ws_.row,
                          &ws_.point_a,
                          &ws_.point_b,
                          &ws_.constraint_points,
                          &ws_.moments};
  const EnergyWeights& w = options_.weights;
  const std::array<const CharacterTargets*, 2> t = {&(*frame.targets)[0], &(*frame.targets)[1]};
  ne->Begin(with_jacobian);
  if (with_jacobian) {
    ws_.moments.Begin();
    Eigen::Matrix<double, 3, Eigen::Dynamic>& T = ne->block_rotation();
    for (int c = 0; c < 2; ++c) {
      const CharacterColumns& cols = layout_.character[c];
      if (cols.translation >= 0) T.middleCols<3>(cols.translation).setIdentity();
      for (int j = 0; j < kNumJoints; ++j) {
        if (cols.rotation[j] >= 0) {
          T.middleCols<3>(cols.rotation[j]) = kin[c].joints.world_rotation[j];
        }
      }
    }
  }
  costs->interaction = AddInteractionEnergy(ctx, frame.constraints, w.interaction);
  costs->direction =
      AddDirectionEnergy(ctx, direction_sets_, {&t[0]->directions, &t[1]->directions},
                         w.direction);
  costs->root = AddRootEnergy(ctx, t, w.root);
  costs->contact = AddContactEnergy(ctx, t, w.contact);
  costs->joint_angle =
      AddJointAngleEnergy(ctx, {&joint_angle_weights_[0], &joint_angle_weights_[1]},
                          {&t[0]->joint_angles, &t[1]->joint_angles}, w.joint_angle);
  costs->smoothness = 0;
  if (frame.previous != nullptr) {
    costs->smoothness = AddSmoothnessEnergy(
        ctx, {&(*frame.previous)[0], &(*frame.previous)[1]}, w.smoothness);
  }
  if (with_jacobian) ws_.moments.Emit(layout_, {&kin[0].joints, &kin[1].joints}, ne);
  ne->Finish();
  return ne->cost;
}

IkSummary TwoCharacterIk::Solve(std::span<const InteractionConstraint> constraints,
                                const std::array<CharacterTargets, 2>& targets,
                                std::array<Pose, 2>* poses, const std::array<Pose, 2>* previous) {
  IkSummary summary;
  if (!ValidateConstraints(characters_[0], characters_[1], constraints)) {
    summary.termination = IkTermination::kInvalidInput;
    return summary;
  }
  ws_.constraint_points.Build({&characters_[0], &characters_[1]}, constraints);
  ws_.pose = *poses;
  LmProblem problem(this, Frame{constraints, &targets, previous}, &summary.initial_energies);
  const LmResult r = SolveLevenbergMarquardt(options_.lm, &problem, &ws_.normal, &ws_.lm);
  *poses = ws_.pose;
  summary.iterations = r.iterations;
  summary.accepted_steps = r.accepted_steps;
  summary.initial_cost = r.initial_cost;
  summary.final_cost = r.final_cost;
  summary.termination = r.termination;
  summary.converged = r.termination != IkTermination::kMaxIterations;
  summary.final_energies = ws_.energies;
  return summary;
}

EnergyCosts TwoCharacterIk::Evaluate(std::span<const InteractionConstraint> constraints,
                                     const std::array<CharacterTargets, 2>& targets,
                                     const std::array<Pose, 2>& poses,
                                     const std::array<Pose, 2>* previous, bool with_jacobian,
                                     JacobianRecorder* recorder) {
  std::array<CharacterKinematics, 2>& kin = ws_.trial_kin;
  for (int c = 0; c < 2; ++c) kin[c].Update(characters_[c].skeleton, poses[c]);
  ws_.constraint_points.Build({&characters_[0], &characters_[1]}, constraints);
  EnergyCosts costs;
  ws_.normal.set_recorder(recorder);
  Accumulate(Frame{constraints, &targets, previous}, poses, kin, &ws_.normal, with_jacobian,
             &costs);
  ws_.normal.set_recorder(nullptr);
  return costs;
}

}  // namespace aura::ik
