// Wavefront OBJ output of a mesh, for looking at generated bodies in any viewer. Debug aid:
// no materials, no normals.
#pragma once

#include <string>

#include "core/common/types.h"

namespace aura {

// Writes `mesh` (positions in metres, 1-based faces) to `path`; returns false if the file
// cannot be written.
bool WriteObj(const TriMesh& mesh, const std::string& path);

}  // namespace aura
