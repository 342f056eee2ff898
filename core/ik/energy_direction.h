// Ed, skeletal pose preservation (paper eq. 11):
//   Ed = sum_i alpha_i |d_i(q) - d-hat_i|^2
// over the DirectionSet entries of each character (bones, root axes, end-effector axes; see
// direction_set.h), d_i = R_world(frame_i) u_i. Residual r = d_i - d-hat_i, Jacobian
// -[d_i]_x R_world_j for each active ancestor-or-self j of frame_i; no translation part.
#pragma once

#include <array>

#include "core/ik/direction_set.h"
#include "core/ik/energy_context.h"

namespace aura::ik {

// Adds lambda * Ed of both characters; returns it. Allocation-free.
double AddDirectionEnergy(const EnergyContext& ctx, const std::array<DirectionSet, 2>& sets,
                          const std::array<const DirectionTargets*, 2>& targets, double lambda);

}  // namespace aura::ik
