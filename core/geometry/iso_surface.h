// Iso-surface extraction from a ScalarGrid by marching tetrahedra: used to build the outer
// boundary of the aura mesh, the {signed distance == offset} surface (paper section 4).
#pragma once

#include "core/common/types.h"
#include "core/geometry/scalar_grid.h"

namespace aura {

// The piecewise-linear surface {value == iso} of the grid's samples, in the grid's frame and
// units (metres). Samples with value < iso are INSIDE, samples with value >= iso OUTSIDE (a
// sample exactly at iso counts as slightly above, so no output vertex sits on a sample and no
// triangle has zero area). Triangles are counter-clockwise seen from outside: normals point
// toward larger values.
//
// Each grid cell is split into 6 tetrahedra around its main diagonal (Kuhn/Freudenthal
// split). The split is the same in every cell, so neighbouring cells cut their shared face
// along the same diagonal and the tetrahedra form a conforming mesh; the zero set of the
// linear interpolant on a conforming tetrahedral mesh with no sample at iso is a closed
// 2-manifold inside the grid. Hence, whenever every border sample is > iso, the result is
// watertight, 2-manifold and consistently oriented by construction (one component per
// connected inside region, holes preserved). If some border sample is < iso the surface is
// open where it meets the border. Each vertex lies on one tetrahedron edge, at the linear
// interpolation of the edge's two samples, and is shared by every triangle that uses that
// edge (welded by edge key: no duplicate vertices). Nothing is dropped or decimated, so the
// output can hold many small triangles; remesh afterwards if needed.
TriMesh ExtractIsoSurface(const ScalarGrid& grid, double iso);

}  // namespace aura
