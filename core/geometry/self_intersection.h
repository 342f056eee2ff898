// Self-intersection check of a triangle mesh: offset surfaces and deformed skins that fold
// through themselves break tetrahedralisation and inside/outside tests, so they are checked
// before the aura mesh is built.
#pragma once

#include <utility>
#include <vector>

#include "core/common/types.h"

namespace aura {

// Pairs (i, j), i < j, of face indices whose triangles intersect other than along their
// shared edge or at their shared vertex. Which pairs count:
//  - no shared vertex index: any contact, including touching within eps;
//  - one shared vertex s: any contact away from s (found as the edge opposite s in one
//    triangle touching the other, which covers both crossing and coplanar overlap);
//  - a shared edge u-v: the triangles lie (within eps) in one plane on the same side of u-v,
//    i.e. folded back onto each other; non-coplanar edge neighbours can only meet along u-v;
//  - the same three vertices: always (a duplicated face).
// Sharing is by vertex index: two distinct vertices at the same position (an unwelded seam)
// are not shared, so their faces are reported. Zero-area faces are skipped (AnalyzeTopology
// reports repeated indices; geometric slivers should be removed by the remesher).
// eps = 1e-9 * bounding-box diagonal, in metres, is the contact tolerance.
// At most max_pairs pairs are returned, sorted; if more exist, which ones are kept is
// unspecified (the search stops early). Runs in parallel with oneTBB over faces with an AABB
// tree as broad phase.
std::vector<std::pair<int, int>> FindSelfIntersections(const TriMesh& mesh, int max_pairs = 1000);

}  // namespace aura
