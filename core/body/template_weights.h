// Skinning weights of the template skin, from the implicit body's primitives: each vertex is
// weighted toward the joints whose primitives are nearest (a Gaussian falloff of the distance
// excess over the nearest one, over ~3.5 cm on the trunk and ~9 mm on the fingers), restricted
// to joints near the nearest one in the kinematic tree and on the same side (so the inner
// thighs and neighbouring fingers never pull on each other), then diffused along the mesh
// and reduced to the four largest (SparsifyWeights).
#pragma once

#include "core/body/implicit_body.h"
#include "core/common/types.h"
#include "core/skinning/skin_weights.h"

namespace aura {

// skin: the template skin (vertices on body's surface). Deterministic.
SkinWeights ComputeTemplateWeights(const TriMesh& skin, const ImplicitBody& body,
                                   int smoothing_iterations = 6);

}  // namespace aura
