// A regular 3D grid of scalar samples (signed distances, densities), the input of iso-surface
// extraction and the output of ComputeSignedDistanceGrid. Plain data: copy it, share it const.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <functional>
#include <vector>

namespace aura {

// Sample (i, j, k) sits at origin + spacing * (i, j, k), in metres, in whatever frame the
// producer names (the rest/character frame for offset surfaces). dims counts samples per axis
// (not cells), each >= 2 for a grid that can be interpolated. values has dims.prod() entries,
// x fastest, then y, then z: values[Index(i, j, k)].
struct ScalarGrid {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  double spacing = 1.0;
  Eigen::Vector3i dims = Eigen::Vector3i::Zero();
  std::vector<double> values;

  std::size_t Index(int i, int j, int k) const {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(dims.x()) *
               (static_cast<std::size_t>(j) + static_cast<std::size_t>(dims.y()) *
                                                  static_cast<std::size_t>(k));
  }
  // World position (metres) of sample (i, j, k).
  Eigen::Vector3d Point(int i, int j, int k) const {
    return origin + spacing * Eigen::Vector3d(i, j, k);
  }
  double At(int i, int j, int k) const { return values[Index(i, j, k)]; }
  std::size_t NumSamples() const {
    return static_cast<std::size_t>(dims.x()) * static_cast<std::size_t>(dims.y()) *
           static_cast<std::size_t>(dims.z());
  }
  // Corner of the last sample: the box [origin, MaxCorner()] is what the samples cover.
  Eigen::Vector3d MaxCorner() const { return Point(dims.x() - 1, dims.y() - 1, dims.z() - 1); }

  // Trilinear interpolation of the samples at p (metres, grid frame). Points outside the
  // sampled box are first clamped onto it, so far away the value of the nearest border sample
  // is returned (a lower bound on distance for a distance grid, never an extrapolation).
  double Sample(const Eigen::Vector3d& p) const;

  // Gradient (value units per metre) of the same trilinear interpolant at p clamped onto the
  // box. The interpolant is only C0 across cell faces; on a face the gradient of the cell
  // with the larger indices is returned. Outside the box this is the gradient at the clamped
  // point (not zero), so it still points the way the field grows.
  Eigen::Vector3d Gradient(const Eigen::Vector3d& p) const;
};

// An empty grid (values zero) with sample 0 at min_corner, that covers at least
// [min_corner, max_corner]: dims = ceil((max - min) / spacing) + 1 per axis (at least 2), so
// the last sample may lie up to one spacing beyond max_corner. spacing > 0, metres.
ScalarGrid MakeGrid(const Eigen::Vector3d& min_corner, const Eigen::Vector3d& max_corner,
                    double spacing);

// values[Index(i,j,k)] = f(Point(i,j,k)) for every sample, evaluated in parallel with oneTBB;
// f must therefore be safe to call concurrently from several threads.
void FillGrid(ScalarGrid* grid, const std::function<double(const Eigen::Vector3d&)>& f);

}  // namespace aura
