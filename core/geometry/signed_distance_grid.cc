#include "core/geometry/signed_distance_grid.h"

#include <tbb/blocked_range3d.h>
#include <tbb/parallel_for.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cassert>
#include <cmath>

#include "core/geometry/triangle_tree.h"

namespace aura {
namespace {

constexpr int kBlock = 4;  // samples per block edge

}  // namespace

ScalarGrid ComputeSignedDistanceGrid(const TriMesh& closed_mesh, double spacing, double padding,
                                     double narrow_band) {
  assert(closed_mesh.F.rows() > 0 && "ComputeSignedDistanceGrid: empty mesh");
  Eigen::AlignedBox3d box;
  for (Eigen::Index v = 0; v < closed_mesh.V.rows(); ++v) box.extend(closed_mesh.V.row(v).transpose());
  const Eigen::Vector3d pad = Eigen::Vector3d::Constant(padding);
  ScalarGrid grid = MakeGrid(box.min() - pad, box.max() + pad, spacing);
  const TriangleTree tree(closed_mesh);

  const Eigen::Vector3i num_blocks = (grid.dims.array() + kBlock - 1) / kBlock;
  tbb::parallel_for(
      tbb::blocked_range3d<int>(0, num_blocks.z(), 0, num_blocks.y(), 0, num_blocks.x()),
      [&](const tbb::blocked_range3d<int>& r) {
        for (int bz = r.pages().begin(); bz != r.pages().end(); ++bz) {
          for (int by = r.rows().begin(); by != r.rows().end(); ++by) {
            for (int bx = r.cols().begin(); bx != r.cols().end(); ++bx) {
              const Eigen::Vector3i lo(bx * kBlock, by * kBlock, bz * kBlock);
              const Eigen::Vector3i hi = (lo.array() + kBlock).min(grid.dims.array());
              // Centre and radius of the samples this block actually holds.
              const Eigen::Vector3d c = 0.5 * (grid.Point(lo.x(), lo.y(), lo.z()) +
                                               grid.Point(hi.x() - 1, hi.y() - 1, hi.z() - 1));
              const double radius = (grid.Point(lo.x(), lo.y(), lo.z()) - c).norm();
              ClosestPointResult closest;
              const double d_c = tree.SignedDistance(c, TriangleTree::kNoBound, &closest);
              const bool far = std::abs(d_c) > narrow_band + radius;
              // Any surface point bounds the distance from above; the last one found is
              // usually close to the next sample's closest point.
              Eigen::Vector3d hint = closest.point;
              for (int k = lo.z(); k < hi.z(); ++k) {
                for (int j = lo.y(); j < hi.y(); ++j) {
                  for (int i = lo.x(); i < hi.x(); ++i) {
                    const Eigen::Vector3d x = grid.Point(i, j, k);
                    double d;
                    if (far) {
                      d = std::copysign(std::abs(d_c) - (x - c).norm(), d_c);
                    } else {
                      // A tiny relative slack keeps rounding from pushing the bound below the
                      // true distance when the hint is the exact answer.
                      const double bound = (x - hint).norm() * (1.0 + 1e-12) + 1e-300;
                      d = tree.SignedDistance(x, bound, &closest);
                      hint = closest.point;
                    }
                    grid.values[grid.Index(i, j, k)] = d;
                  }
                }
              }
            }
          }
        }
      });
  return grid;
}

}  // namespace aura
