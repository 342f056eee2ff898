// Eb, root position (paper eq. 12):  Eb = |r0(q) - r0-hat|^2, r0 = the root (pelvis) world
//   position = Pose::root_position; Jacobian I in the root translation block.
// Eg, foot-ground contact (paper eq. 13):  Eg = sum_i I(i) |g_i(q) - g-hat_i|^2, g_i the world
//   position of a joint (the ankles/feet in contact; any joint may be targeted). A joint
//   position is a point rigidly attached to that joint, so its Jacobian is
//   -[g_i - p_j]_x R_world_j for each proper ancestor j, plus I for the root translation.
// Both are in decimetres (kPositionEnergyScale, ik_types.h).
#pragma once

#include <array>

#include "core/ik/energy_context.h"
#include "core/ik/ik_types.h"

namespace aura::ik {

// Adds lambda * Eb of both characters; returns it.
double AddRootEnergy(const EnergyContext& ctx,
                     const std::array<const CharacterTargets*, 2>& targets, double lambda);

// Adds lambda * Eg of both characters (targets with weight 0 are skipped); returns it.
double AddContactEnergy(const EnergyContext& ctx,
                        const std::array<const CharacterTargets*, 2>& targets, double lambda);

}  // namespace aura::ik
