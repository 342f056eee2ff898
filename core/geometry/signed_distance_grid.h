// Signed distance to a closed mesh sampled on a regular grid: the field whose iso-surface at
// the aura radius is the aura mesh's outer boundary (paper section 4).
#pragma once

#include <limits>

#include "core/common/types.h"
#include "core/geometry/scalar_grid.h"

namespace aura {

// A grid over the mesh's bounding box grown by `padding` (metres) on every side, with sample
// spacing `spacing` (metres, > 0), in the mesh's frame; each sample holds the signed distance
// to the mesh (metres, negative inside), by TriangleTree::SignedDistance (pseudo-normal sign),
// so closed_mesh must be a closed, outward-oriented 2-manifold. Parallel with oneTBB.
//
// narrow_band (metres): samples with |d| <= narrow_band are exact. Farther ones may instead
// hold a lower bound: the correct sign and a magnitude in [|d| - 5.2 * spacing, |d|], always
// > narrow_band. An iso-surface at iso is then exactly the one of the exact grid if
// narrow_band >= |iso| + sqrt(3) * spacing (every grid edge it crosses has both samples
// exact), which is what the aura boundary needs, and most exact queries in large empty
// regions are skipped. The default (infinity) computes every sample exactly.
//
// How the bound is obtained: samples are processed in blocks of 4^3; the block centre c gets
// an exact distance d_c, and if |d_c| > narrow_band + r (r <= 1.5 sqrt(3) spacing: the block
// centre-to-corner radius) every sample x of the block gets sign(d_c) * (|d_c| - |x - c|),
// by the 1-Lipschitz property of the distance. Exact queries reuse the neighbouring sample's
// closest point as a search bound, which keeps them fast too.
ScalarGrid ComputeSignedDistanceGrid(
    const TriMesh& closed_mesh, double spacing, double padding,
    double narrow_band = std::numeric_limits<double>::infinity());

}  // namespace aura
