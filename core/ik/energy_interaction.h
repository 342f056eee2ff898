// Es, the skin-level spatial relationship (paper eq. 9):
//   Es = sum_i w_i |p_t,i(q') - x_i(q)|^2, in decimetres (kPositionEnergyScale, ik_types.h)
// x_i: skin vertex of character c (LBS of its skin, eq. 1, depends on q_c);
// p_t,i = sum_k b_k x*_k (eq. 7): barycentric point of a tet of the partner's aura, each x*_k
// an LBS aura vertex (aura weights), depending on the partner's q'. The residual
// r = p_t - x therefore has Jacobian blocks in BOTH characters' columns:
//   d r / d delta(partner) = + d p_t / d delta,  d r / d delta(c) = - d x / d delta
// (point_jacobian.h), with up to 4 (skin) and 16 (tet: 4 vertices x 4) influences.
//
// A one-sided constraint (InteractionConstraint::normal, the penetration guard's) has the
// residual n n^T (p_t - x) while x is below p_t along n, and none above it.
//
// The blended points depend on the constraints only, not on the pose, so a solve merges them
// once (ConstraintPoints) and every linearisation and trial reads them. The H blocks between
// the points' rigid chains are summed by moments (interaction_moments.h).
#pragma once

#include <span>
#include <vector>

#include "core/ik/energy_context.h"
#include "core/ik/ik_types.h"

namespace aura::ik {

// The skin point x_i and the tet point p_t,i of every constraint, merged per joint.
class ConstraintPoints {
 public:
  // Storage for this many constraints is reserved at construction; Build allocates only for
  // more.
  static constexpr int kReservedConstraints = 1024;
  ConstraintPoints();

  void Build(const std::array<const IkCharacter*, 2>& characters,
             std::span<const InteractionConstraint> constraints);
  int size() const { return static_cast<int>(offsets_.size() / 2); }
  // Constraint i's skin point (on its character) and tet point (on the partner).
  PointInfluences skin(int i) const { return View(2 * i); }
  PointInfluences tet(int i) const { return View(2 * i + 1); }

 private:
  void Append(const BlendedPoint& p);
  PointInfluences View(int k) const {
    const int begin = offsets_[k], end = offsets_[k + 1];
    return {end - begin, joint_.data() + begin, weight_.data() + begin,
            weighted_rest_.data() + begin};
  }
  std::vector<int> joint_;
  std::vector<double> weight_;
  std::vector<Eigen::Vector3d> weighted_rest_;
  // Point k (2 per constraint) is [offsets_[k], offsets_[k + 1]) of the arrays above;
  // offsets_[0] = 0.
  std::vector<int> offsets_;
  BlendedPoint scratch_;
};

// Adds lambda * Es; returns it. Allocation-free. ctx.constraint_points must hold `constraints`
// (Build), and with a Jacobian ctx.moments receives the rigid-chain moments.
double AddInteractionEnergy(const EnergyContext& ctx,
                            std::span<const InteractionConstraint> constraints, double lambda);

// The residual p_t,i - x_i of one constraint at the context's poses (tests, diagnostics).
Eigen::Vector3d InteractionResidual(const EnergyContext& ctx, const InteractionConstraint& c);

// True if every index is in range (character 0/1, skin vertex, tet) and weights are >= 0.
bool ValidateConstraints(const IkCharacter& a, const IkCharacter& b,
                         std::span<const InteractionConstraint> constraints);

}  // namespace aura::ik
