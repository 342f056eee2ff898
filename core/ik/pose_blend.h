// Temporal interpolation of the per-frame IK result (paper section 6): the pose applied to the
// character is the solved pose q*(t) blended with the previous frame's q(t-1), the root
// position linearly and every joint rotation by slerp.
#pragma once

#include "core/skeleton/skeleton.h"

namespace aura::ik {

// out = blend(previous, solved, factor): factor = 0 gives `previous`, 1 gives `solved`
// (factor in [0, 1]). Slerp takes the shorter arc. `out` may alias either input.
// Allocation-free.
void BlendPoses(const Pose& previous, const Pose& solved, double factor, Pose* out);

}  // namespace aura::ik
