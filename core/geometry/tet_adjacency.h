// Face adjacency of a tetrahedral mesh: which tet lies across each face. The narrow phase walks
// from a point's tet of the previous frame to its tet of this frame through these links
// (narrow_phase.h), far cheaper than locating the point from scratch.
#pragma once

#include <Eigen/Core>

#include "core/common/types.h"

namespace aura {

// Row t, column k: the tet that shares the face of tet t opposite its vertex k (the face made
// of T's other three vertices), or -1 when that face is on the boundary. A face held by more
// than two tets (a non-manifold mesh) links none of them.
using TetNeighbors = Eigen::Matrix<int, Eigen::Dynamic, 4, Eigen::RowMajor>;

TetNeighbors ComputeTetNeighbors(const Tetrahedra& T);

}  // namespace aura
