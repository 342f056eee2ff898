// The solver's parameter vector and its increments (paper section 6: q = (q_A, q_B)).
//
// Each iteration solves for an increment delta, laid out in 3-wide blocks:
//   root translation of character c:  r_c <- r_c + delta_r          (world frame, metres)
//   rotation of joint j of c:          R_j <- R_j Exp(delta_j)      (delta_j in joint j's own
//                                      frame, radians: a right perturbation of the local
//                                      rotation, which equals a left perturbation of the world
//                                      rotation by Exp(R_world_j delta_j))
// With every variable active that is 2 x (3 + 52 x 3) = 318 unknowns. Frozen variables have
// column -1 and keep their value.
#pragma once

#include <array>

#include <Eigen/Core>

#include "core/skeleton/skeleton.h"

namespace aura::ik {

struct CharacterColumns {
  int translation = -1;                  // first column of the root translation block
  std::array<int, kNumJoints> rotation;  // first column of each joint's rotation block
};

struct VariableLayout {
  std::array<CharacterColumns, 2> character;
  int num_parameters = 0;  // a multiple of 3
};

VariableLayout MakeVariableLayout(const std::array<std::array<bool, kNumJoints>, 2>& joints,
                                  const std::array<bool, 2>& root_translation);

// poses[c] <- poses[c] (+) delta for both characters (quaternions renormalised).
// Allocation-free.
void ApplyIncrement(const VariableLayout& layout, const Eigen::VectorXd& delta,
                    std::array<Pose, 2>* poses);

}  // namespace aura::ik
