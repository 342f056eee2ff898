#include "core/geometry/scalar_grid.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cassert>
#include <cmath>

namespace aura {
namespace {

// The cell holding p (clamped onto the box) and p's local coordinates in it, in [0, 1]^3.
// The cell index stops at dims - 2 so that a point on the last sample plane still has a
// complete cell (with local coordinate 1).
void Locate(const ScalarGrid& grid, const Eigen::Vector3d& p, Eigen::Vector3i* cell,
            Eigen::Vector3d* local) {
  assert(grid.dims.minCoeff() >= 2 && "ScalarGrid: need at least 2 samples per axis");
  for (int a = 0; a < 3; ++a) {
    const double max_u = static_cast<double>(grid.dims[a] - 1);
    const double u = std::clamp((p[a] - grid.origin[a]) / grid.spacing, 0.0, max_u);
    const int c = std::min(static_cast<int>(std::floor(u)), grid.dims[a] - 2);
    (*cell)[a] = c;
    (*local)[a] = u - c;
  }
}

}  // namespace

double ScalarGrid::Sample(const Eigen::Vector3d& p) const {
  Eigen::Vector3i c;
  Eigen::Vector3d t;
  Locate(*this, p, &c, &t);
  double result = 0.0;
  for (int corner = 0; corner < 8; ++corner) {
    const int dx = corner & 1, dy = (corner >> 1) & 1, dz = (corner >> 2) & 1;
    const double w = (dx ? t.x() : 1.0 - t.x()) * (dy ? t.y() : 1.0 - t.y()) *
                     (dz ? t.z() : 1.0 - t.z());
    result += w * At(c.x() + dx, c.y() + dy, c.z() + dz);
  }
  return result;
}

Eigen::Vector3d ScalarGrid::Gradient(const Eigen::Vector3d& p) const {
  Eigen::Vector3i c;
  Eigen::Vector3d t;
  Locate(*this, p, &c, &t);
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  for (int corner = 0; corner < 8; ++corner) {
    const int dx = corner & 1, dy = (corner >> 1) & 1, dz = (corner >> 2) & 1;
    const double wx = dx ? t.x() : 1.0 - t.x();
    const double wy = dy ? t.y() : 1.0 - t.y();
    const double wz = dz ? t.z() : 1.0 - t.z();
    // d/dt of (t) is +1 and of (1 - t) is -1.
    const double sx = dx ? 1.0 : -1.0, sy = dy ? 1.0 : -1.0, sz = dz ? 1.0 : -1.0;
    const double v = At(c.x() + dx, c.y() + dy, c.z() + dz);
    g += v * Eigen::Vector3d(sx * wy * wz, wx * sy * wz, wx * wy * sz);
  }
  return g / spacing;
}

ScalarGrid MakeGrid(const Eigen::Vector3d& min_corner, const Eigen::Vector3d& max_corner,
                    double spacing) {
  assert(spacing > 0.0 && "MakeGrid: spacing must be positive");
  ScalarGrid grid;
  grid.origin = min_corner;
  grid.spacing = spacing;
  for (int a = 0; a < 3; ++a) {
    const double extent = std::max(0.0, max_corner[a] - min_corner[a]);
    // The 1e-9 keeps an extent that is an exact multiple of spacing from gaining a sample to
    // rounding noise.
    grid.dims[a] = std::max(2, static_cast<int>(std::ceil(extent / spacing - 1e-9)) + 1);
  }
  grid.values.assign(grid.NumSamples(), 0.0);
  return grid;
}

void FillGrid(ScalarGrid* grid, const std::function<double(const Eigen::Vector3d&)>& f) {
  grid->values.resize(grid->NumSamples());
  const int nx = grid->dims.x(), ny = grid->dims.y(), nz = grid->dims.z();
  // One task per x-row keeps the writes of a task contiguous.
  tbb::parallel_for(tbb::blocked_range<int>(0, ny * nz), [&](const tbb::blocked_range<int>& r) {
    for (int row = r.begin(); row != r.end(); ++row) {
      const int j = row % ny, k = row / ny;
      for (int i = 0; i < nx; ++i) grid->values[grid->Index(i, j, k)] = f(grid->Point(i, j, k));
    }
  });
}

}  // namespace aura
