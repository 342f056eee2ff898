// Linear blend skinning, paper eq. (1): x(q) = sum_i w_i T_i(q) T_i(0)^-1 x(0).
#pragma once

#include "core/common/types.h"
#include "core/skeleton/skeleton.h"
#include "core/skinning/skin_weights.h"

namespace aura {

// rest: #V x 3 rest positions, metres, character frame. out: #V x 3 world positions; resized
// only if its size differs (so a reused buffer makes this allocation-free).
void SkinVertices(const SkinWeights& weights, const SkinningTransforms& world_from_rest,
                  const Vertices& rest, Vertices* out);

}  // namespace aura
