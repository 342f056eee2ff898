// Inputs, options and results of the two-character retargeting IK (paper section 6, eq. 8):
//   q* = argmin_q  ls Es + ld Ed + lb Eb + lg Eg + lt Et  (+ lv Ev, optional smoothness)
// over q = (q_A, q_B), each q = root position (3) + one local rotation per joint (52 x 3).
//
// Units and frames: metres, radians; positions and directions in the world frame; local
// rotations as in skeleton.h (a joint's rotation relative to its parent, the root's to the
// world). Every energy is a sum of weighted squared 3-vector residuals, so the reported
// costs are exactly the terms of eq. (8) (no factor 1/2).
#pragma once

#include <array>
#include <span>

#include <Eigen/Core>

#include "core/common/types.h"
#include "core/ik/direction_set.h"
#include "core/skeleton/skeleton.h"
#include "core/skinning/skin_weights.h"

namespace aura::ik {

// One target character's immutable data, borrowed by const reference: everything referred to
// must outlive the TwoCharacterIk built from it. Frames: rest, character frame (skeleton.h).
struct IkCharacter {
  const Skeleton& skeleton;
  const Vertices& skin_rest;          // #S x 3 skin rest positions
  const SkinWeights& skin_weights;    // #S rows (paper eq. 1)
  const Vertices& aura_rest;          // #V x 3 aura rest positions (aura_mesh.h)
  const Tetrahedra& aura_tets;        // #T x 4 indices into aura_rest
  const SkinWeights& aura_weights;    // #V rows
};

// An interaction point (paper section 5.2, eqs. 7 and 9): skin vertex `skin_vertex` of
// character `character` (0 = A, 1 = B) should lie at p_t = sum_k barycentric[k] x*_k, where
// x*_k are the skinned vertices of tet `partner_tet` of the OTHER character's aura.
struct InteractionConstraint {
  int character = 0;
  int skin_vertex = 0;
  int partner_tet = 0;
  Eigen::Vector4d barycentric = Eigen::Vector4d::Constant(0.25);  // sums to 1
  double weight = 1;  // w_i of eq. (10), computed by the caller, >= 0
  // Zero: the paper's constraint, x_i held at p_t. A unit world vector n (the partner's outward
  // skin normal at p_t): a one-sided constraint that only keeps x_i from going below p_t along
  // n, residual min(0, n . (x_i - p_t)) n; above, it costs nothing (non-penetration: it can
  // stay in place over several frames without holding the bodies together).
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  bool one_sided() const { return normal.x() != 0 || normal.y() != 0 || normal.z() != 0; }
};

// A world-position target for a joint (paper eq. 13: the foot joints when in contact).
struct PositionTarget {
  int joint = kLeftAnkle;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // world, metres
  double weight = 1;  // the indicator I(i) of eq. (13); 0 disables the target
};
inline constexpr int kMaxPositionTargets = 8;

// Per-frame targets of one character.
struct CharacterTargets {
  Eigen::Vector3d root_position = Eigen::Vector3d::Zero();  // eq. (12) r0-hat, world, metres
  DirectionTargets directions;  // eq. (11) d-hat, unit world vectors, layout of direction_set.h
  Pose joint_angles;            // eq. (14) R-hat per joint (root_position unused)
  std::array<PositionTarget, kMaxPositionTargets> positions;  // eq. (13)
  int num_positions = 0;
};

// The length unit of the position energies Es (eq. 9), Eb (eq. 12) and Eg (eq. 13): each
// squared residual in m^2 is multiplied by kPositionEnergyScale. The lambdas are the
// paper's, which leaves their units unsaid, and Ed's residuals are unit direction vectors,
// so this unit sets how many degrees of bone direction a centimetre of contact is worth.
// Measured on the four generated scenes retargeted to three target pairs (12 batch runs,
// kContact weights, penetration guard on; in bounds: contact_preservation >= 0.9,
// penetration at most 1 cm deeper than the source's, mean bone direction error <= 10
// degrees; measured with the guard's constraints held at their points, before they became
// one-sided): decimetres keep 7 runs in bounds (contact_preservation down to 0.69: a fist
// stays 2 cm off a thinner partner's torso); 5 cm keeps 10; 3 cm 11-12 (contact 0.946-1.0,
// mean bone direction error at most 4.4 degrees; the hug onto heavy + short sat at its
// penetration bound, 2.88-3.13 cm against 2.90-2.93, which the one-sided guard brings to
// 1.81); 1 cm 10, too stiff: holding every contact, a hug sinks 6-7 cm into the partner.
inline constexpr double kPositionEnergyUnitM = 0.03;
inline constexpr double kPositionEnergyScale = 1.0 / (kPositionEnergyUnitM * kPositionEnergyUnitM);

// Energy weights lambda of eq. (8); the paper's values are the defaults.
struct EnergyWeights {
  double interaction = 3.0;    // ls, Es eq. (9)
  double direction = 1.0;      // ld, Ed eq. (11)
  double root = 0.3;           // lb, Eb eq. (12)
  double contact = 0.5;        // lg, Eg eq. (13)
  double joint_angle = 0.1;    // lt, Et eq. (14)
  double smoothness = 0.0;     // lv, |q - q_prev|^2 (future work of the paper); off
};

// Per-energy costs, each already multiplied by its lambda.
struct EnergyCosts {
  double interaction = 0, direction = 0, root = 0, contact = 0, joint_angle = 0,
         smoothness = 0;
  double Total() const {
    return interaction + direction + root + contact + joint_angle + smoothness;
  }
};

struct LmOptions {
  int max_iterations = 10;            // attempted steps (accepted or rejected)
  double gradient_tolerance = 1e-10;  // stop when max |J^T r| <= this
  double step_tolerance = 1e-9;       // stop when |delta| <= this (radians / metres)
  // Stop when an accepted step lowers the cost by less than this, relative. 1e-6 ends a
  // warm-started frame after ~3 iterations (aura-micro-bench Ik/Frame); lower it for tight solutions.
  double function_tolerance = 1e-6;
  double cost_tolerance = 1e-20;      // stop when the cost is <= this
  double initial_mu = 1e-4;           // damping, relative to the clamped diagonal D
  double min_diagonal = 1e-6;         // D = clamp(diag(J^T J), min, max) (as Ceres)
  double max_diagonal = 1e32;
};

struct IkOptions {
  EnergyWeights weights;
  DirectionOptions directions;          // alpha_i of eq. (11) and the end-effector axes
  double swing_beta = 1.0;              // beta_i of eq. (14), swing components
  double twist_beta = 10.0;             // beta_i of eq. (14), twist about the bone axis
  LmOptions lm;
  // Variables optimised (fixed at construction): a frozen joint keeps its warm-start rotation.
  std::array<std::array<bool, kNumJoints>, 2> optimize_joint = [] {
    std::array<std::array<bool, kNumJoints>, 2> all;
    for (auto& a : all) a.fill(true);
    return all;
  }();
  std::array<bool, 2> optimize_root_translation = {true, true};
};

enum class IkTermination { kGradient, kStep, kFunction, kCost, kMaxIterations, kInvalidInput };

struct IkSummary {
  int iterations = 0;           // attempted LM steps (accepted + rejected)
  int accepted_steps = 0;
  double initial_cost = 0;      // eq. (8) at the warm start
  double final_cost = 0;        // eq. (8) at the returned poses
  bool converged = false;       // a tolerance was met (not the iteration cap, valid input)
  IkTermination termination = IkTermination::kMaxIterations;
  EnergyCosts initial_energies;
  EnergyCosts final_energies;
};

}  // namespace aura::ik
