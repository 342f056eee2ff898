// Meshing of the body template skin: the implicit body is sampled on a regular grid, its zero
// set extracted (a fine, watertight, badly shaped mesh) and then remeshed isotropically to a
// target vertex count with a sizing field (fine on fingers, face, hands and feet, coarse on
// the trunk) while projecting every vertex back onto the implicit surface.
#pragma once

#include <functional>
#include <string_view>

#include "core/body/implicit_body.h"
#include "core/common/types.h"

namespace aura {

struct TemplateSkinOptions {
  int target_vertices = 7000;
  double grid_spacing = 0.004;  // metres; must resolve the ~6 mm gaps between fingers
  int remesh_iterations = 8;
};

// Closed, outward-oriented 2-manifold skin of `body`, vertices on its zero set (to the
// projection's tolerance), about target_vertices vertices (within ~10%).
TriMesh MeshTemplateSkin(const ImplicitBody& body, const TemplateSkinOptions& options,
                         const std::function<void(std::string_view)>& progress = {});

}  // namespace aura
