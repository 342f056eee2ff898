// Every mutable buffer of a TwoCharacterIk solve (the "data" of Pinocchio's model/data split):
// both characters' kinematics at the current and trial poses, the normal equations, the LM
// buffers and the residual scratch. Sized once for the variable count at construction; the
// constraints' merged points have room for ConstraintPoints::kReservedConstraints, so Solve
// allocates nothing after construction up to that many constraints.
#pragma once

#include <array>

#include "core/ik/energy_context.h"
#include "core/ik/energy_interaction.h"
#include "core/ik/interaction_moments.h"
#include "core/ik/lm_solver.h"
#include "core/ik/normal_equations.h"
#include "core/ik/point_jacobian.h"

namespace aura::ik {

struct IkWorkspace {
  explicit IkWorkspace(int num_parameters);

  std::array<Pose, 2> pose;        // current iterate
  std::array<Pose, 2> trial_pose;  // current (+) delta
  std::array<CharacterKinematics, 2> kin, trial_kin;
  EnergyCosts energies, trial_energies;

  NormalEquations normal;        // H, g at the current iterate
  NormalEquations trial_normal;  // cost-only evaluations (no H, g)
  LmWorkspace lm;

  PointJacobian point_jacobian;
  SparseRow3 row;
  BlendedPoint point_a, point_b;
  ConstraintPoints constraint_points;  // of the constraints being solved
  InteractionMoments moments;
};

}  // namespace aura::ik
