#include "core/body/narrow_band.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include <tbb/parallel_for.h>

namespace aura {
namespace {

// Coarse blocks of 8^3 samples, refined into 2^3-sample sub-blocks: the coarse test throws
// away the bulk of the inside and outside cheaply, the fine one keeps the evaluated shell
// about two cells thick on either side of the surface.
constexpr int kCoarse = 8, kFine = 2;

struct Range {
  Eigen::Vector3i lo, hi;  // sample indices [lo, hi)
};

}  // namespace

NarrowBandStats FillGridNearSurface(ScalarGrid* grid, const std::function<double(const Eigen::Vector3d&)>& f,
                                    double lipschitz) {
  grid->values.resize(grid->NumSamples());
  const Eigen::Vector3i dims = grid->dims;
  const double h = grid->spacing;
  const double cell_diagonal = std::sqrt(3.0) * h;
  const Eigen::Vector3i blocks = (dims.array() + kCoarse - 1) / kCoarse;
  std::atomic<std::size_t> evaluated{0};

  // Centre of the block's samples, and the radius of the ball around it holding them.
  auto centre_radius = [&](const Range& r, Eigen::Vector3d* c) {
    const Eigen::Vector3d lo = grid->Point(r.lo.x(), r.lo.y(), r.lo.z());
    const Eigen::Vector3d hi = grid->Point(r.hi.x() - 1, r.hi.y() - 1, r.hi.z() - 1);
    *c = 0.5 * (lo + hi);
    return 0.5 * (hi - lo).norm();
  };
  auto fill = [&](const Range& r, double value) {
    for (int k = r.lo.z(); k < r.hi.z(); ++k)
      for (int j = r.lo.y(); j < r.hi.y(); ++j)
        for (int i = r.lo.x(); i < r.hi.x(); ++i) grid->values[grid->Index(i, j, k)] = value;
  };
  // True (and the block filled) when the block is provably away from every crossed cell.
  auto skip = [&](const Range& r, std::size_t* count) {
    Eigen::Vector3d c;
    const double radius = centre_radius(r, &c);
    const double v = f(c);
    ++*count;
    if (std::abs(v) <= lipschitz * (radius + cell_diagonal)) return false;
    fill(r, v);
    return true;
  };

  tbb::parallel_for(0, blocks.prod(), [&](int b) {
    const Eigen::Vector3i bi(b % blocks.x(), (b / blocks.x()) % blocks.y(), b / (blocks.x() * blocks.y()));
    const Range coarse{bi * kCoarse, (bi * kCoarse + Eigen::Vector3i::Constant(kCoarse)).cwiseMin(dims)};
    std::size_t count = 0;
    if (!skip(coarse, &count)) {
      for (int sk = coarse.lo.z(); sk < coarse.hi.z(); sk += kFine)
        for (int sj = coarse.lo.y(); sj < coarse.hi.y(); sj += kFine)
          for (int si = coarse.lo.x(); si < coarse.hi.x(); si += kFine) {
            const Eigen::Vector3i lo(si, sj, sk);
            const Range fine{lo, (lo + Eigen::Vector3i::Constant(kFine)).cwiseMin(coarse.hi)};
            if (skip(fine, &count)) continue;
            for (int k = fine.lo.z(); k < fine.hi.z(); ++k)
              for (int j = fine.lo.y(); j < fine.hi.y(); ++j)
                for (int i = fine.lo.x(); i < fine.hi.x(); ++i)
                  grid->values[grid->Index(i, j, k)] = f(grid->Point(i, j, k));
            count += static_cast<std::size_t>((fine.hi - fine.lo).prod());
          }
    }
    evaluated += count;
  });
  return {evaluated.load(), grid->NumSamples()};
}

}  // namespace aura
