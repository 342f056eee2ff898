// Sampling an implicit function on a fine grid only near its zero set. Iso-surface extraction
// (iso_surface.h) reads only the samples of cells the surface crosses, so every other sample
// needs nothing but the right sign. Blocks of samples are tested from their centre with a
// Lipschitz bound: a block farther from the surface than its own radius plus one cell
// diagonal (times `lipschitz`) cannot touch a crossed cell and is filled with the centre's
// value instead of being evaluated. The result extracts to exactly the surface of the dense
// grid (FillGrid) whenever |f(x) - f(y)| <= lipschitz |x - y|, and is deterministic.
#pragma once

#include <cstddef>
#include <functional>

#include <Eigen/Core>

#include "core/geometry/scalar_grid.h"

namespace aura {

struct NarrowBandStats {
  std::size_t evaluated = 0;  // samples where f was called (plus block centres)
  std::size_t total = 0;      // samples in the grid
};

// Fills every sample of `grid` (dims and spacing set, e.g. by MakeGrid) with f or, far from
// the zero set, with a value of f's sign there. f must be safe to call concurrently (oneTBB).
NarrowBandStats FillGridNearSurface(ScalarGrid* grid, const std::function<double(const Eigen::Vector3d&)>& f,
                                    double lipschitz = 1.5);

}  // namespace aura
