// Untangling a tet mesh map: moving free vertices until every tet of a region is positively
// oriented, by minimising the regularised distortion energy of Garanzha et al. ("Foldover-free
// maps in 50 lines of code", SIGGRAPH 2021) with L-BFGS while its regulariser eps shrinks.
//
// Per tet, with F its deformation gradient from the rest shape and D = det F:
//   f(F) = (1 - theta) tr(F^T F) / chi(D)^(2/3) + theta (D^2 + 1) / chi(D),
//   chi(D) = (D + sqrt(eps^2 + D^2)) / 2,
// weighted by the rest volume. chi > 0 for every D, so the energy is finite on inverted tets
// and pulls them open; as eps -> 0 it becomes a barrier. Unlike a per-vertex search, all free
// vertices of the region move together, which is what a fold whose every vertex is hemmed in
// by its neighbours needs.
#pragma once

#include <vector>

#include "core/aura/tet_fem.h"
#include "core/common/types.h"

namespace aura {

struct UntangleOptions {
  // Shape term vs volume term (theta of the energy above).
  double theta = 0.5;
  int max_rounds = 40;             // eps updates
  int iterations_per_round = 200;  // L-BFGS iterations for one eps
  // Stop once every tet of the region has det F above this (its volume over its rest volume).
  double min_volume_ratio = 0.05;
};

struct UntangleReport {
  int rounds = 0;
  int iterations = 0;  // L-BFGS iterations over all rounds
  double min_volume_ratio_before = 0;
  double min_volume_ratio = 0;  // after
  bool untangled = false;       // min_volume_ratio > 0
};

// The energy of one tet of unit rest volume with deformation gradient F, and its derivative.
double TetDistortionEnergy(const Eigen::Matrix3d& F, double eps, double theta,
                           Eigen::Matrix3d* dE_dF = nullptr);

// rest: the rest shape of T (gradients and volumes); free_vertices: rows of *x allowed to move
// (sorted, no repeats); every tet with one of them is in the region. *x is updated in place;
// rows outside free_vertices never change.
UntangleReport UntangleRegion(const TetGradients& rest, const Tetrahedra& T,
                              const std::vector<std::vector<int>>& vertex_tets,
                              const std::vector<int>& free_vertices, const UntangleOptions& options,
                              Vertices* x);

}  // namespace aura
