// Es, the skin-level spatial relationship (paper eq. 9):
//   Es = sum_i w_i |p_t,i(q') - x_i(q)|^2, in decimetres (kPositionEnergyScale, ik_types.h)
// x_i: skin vertex of character c (LBS of its skin, eq. 1, depends on q_c);
// p_t,i = sum_k b_k x*_k (eq. 7): barycentric point of a tet of the partner's aura, each x*_k
// an LBS aura vertex (aura weights), depending on the partner's q'. The residual
// r = p_t - x therefore has Jacobian blocks in BOTH characters' columns:
//   d r / d delta(partner) = + d p_t / d delta,  d r / d delta(c) = - d x / d delta
// (point_jacobian.h), with up to 4 (skin) and 16 (tet: 4 vertices x 4) influences.
#pragma once

#include <span>

#include "core/ik/energy_context.h"
#include "core/ik/ik_types.h"

namespace aura::ik {

// Adds lambda * Es; returns it. Allocation-free.
double AddInteractionEnergy(const EnergyContext& ctx,
                            std::span<const InteractionConstraint> constraints, double lambda);

// The residual p_t,i - x_i of one constraint at the context's poses (tests, diagnostics).
Eigen::Vector3d InteractionResidual(const EnergyContext& ctx, const InteractionConstraint& c);

// True if every index is in range (character 0/1, skin vertex, tet) and weights are >= 0.
bool ValidateConstraints(const IkCharacter& a, const IkCharacter& b,
                         std::span<const InteractionConstraint> constraints);

}  // namespace aura::ik
