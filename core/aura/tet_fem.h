// Linear (P1) finite elements on a tetrahedral mesh: the shared building blocks of the ARAP
// fit (arap_fit.h) and the biharmonic aura weights (aura_weights.h).
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "absl/status/statusor.h"
#include "core/common/types.h"

namespace aura {

// Per tet t: volume (m^3) and the gradients of its four hat functions, rows of a 4 x 3
// matrix (1/m), so that the deformation gradient of positions x is F = sum_i x_i g_i^T.
struct TetGradients {
  std::vector<Eigen::Matrix<double, 4, 3>> gradients;
  Eigen::VectorXd volumes;
};

// Requires positively oriented tets with volume > 0; INVALID_ARGUMENT otherwise (the FEM
// matrices of an inverted tet are meaningless).
absl::StatusOr<TetGradients> ComputeTetGradients(const Vertices& V, const Tetrahedra& T);

// Stiffness (cotangent Laplacian) K_ij = sum_t w_t vol_t g_i . g_j, #V x #V, symmetric
// positive semi-definite with constants in its kernel. tet_weight: optional per-tet factor
// (1 if empty).
Eigen::SparseMatrix<double> StiffnessMatrix(const TetGradients& grads, const Tetrahedra& T,
                                            int num_vertices,
                                            const Eigen::VectorXd& tet_weight = {});

// Lumped mass: each vertex gets a quarter of the volume of every tet around it, m^3.
Eigen::VectorXd LumpedMass(const TetGradients& grads, const Tetrahedra& T, int num_vertices);

}  // namespace aura
