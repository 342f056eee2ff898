// Wavefront OBJ text of a triangle mesh, for outside tools and viewers: an optional comment
// line, one "v x y z" line per vertex (9 significant digits: nanometres at body scale) and one
// "f a b c" line per triangle with OBJ's 1-based indices. No normals, texture coordinates or
// materials.
#pragma once

#include <iosfwd>
#include <string_view>

#include "core/common/types.h"

namespace aura {

// Writes `mesh` (positions in the owner's units and frame) to `out`. A non-empty `comment`
// (one line, without the '#') comes first as "# comment". The stream's precision is restored
// afterwards; the caller checks the stream's state for write errors.
void WriteObj(const TriMesh& mesh, std::ostream& out, std::string_view comment = {});

}  // namespace aura
