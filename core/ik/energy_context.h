// What every energy term (paper eqs. 9, 11-14) needs to add its residuals to the normal
// equations: both characters' data and current kinematics, the variable layout, and reusable
// scratch. Built by TwoCharacterIk on its workspace; holds only pointers (no ownership).
#pragma once

#include <array>

#include "core/ik/ik_types.h"
#include "core/ik/ik_variables.h"
#include "core/ik/interaction_moments.h"
#include "core/ik/normal_equations.h"
#include "core/ik/point_jacobian.h"

namespace aura::ik {

class ConstraintPoints;

struct EnergyContext {
  std::array<const IkCharacter*, 2> character;
  const VariableLayout* layout;
  std::array<const CharacterKinematics*, 2> kin;  // at the poses being evaluated
  std::array<const Pose*, 2> pose;
  NormalEquations* ne;
  // Scratch.
  PointJacobian* point_jacobian;
  SparseRow3* row;
  BlendedPoint* point_a;
  BlendedPoint* point_b;
  // Es: the constraints' merged points, and the moments of their rigid chains.
  const ConstraintPoints* constraint_points;
  InteractionMoments* moments;

  const CharacterColumns& cols(int c) const { return layout->character[c]; }
  bool with_jacobian() const { return ne->with_jacobian(); }
};

}  // namespace aura::ik
