#include "core/aura/tet_fem.h"

#include <string>

#include <Eigen/LU>

namespace aura {

absl::StatusOr<TetGradients> ComputeTetGradients(const Vertices& V, const Tetrahedra& T) {
  TetGradients out;
  out.gradients.resize(T.rows());
  out.volumes.resize(T.rows());
  for (int t = 0; t < T.rows(); ++t) {
    const Eigen::Vector3d x0 = V.row(T(t, 0)).transpose();
    Eigen::Matrix3d Dm;
    for (int k = 0; k < 3; ++k) Dm.col(k) = V.row(T(t, k + 1)).transpose() - x0;
    const double vol = Dm.determinant() / 6.0;
    if (!(vol > 0))
      return absl::InvalidArgumentError("ComputeTetGradients: tet " + std::to_string(t) +
                                        " has signed volume " + std::to_string(vol));
    // F = Ds Dm^-1 = sum_k (x_k - x_0) B.row(k-1): g_k = B.row(k-1), g_0 = -sum g_k.
    const Eigen::Matrix3d B = Dm.inverse();
    Eigen::Matrix<double, 4, 3>& G = out.gradients[t];
    G.bottomRows<3>() = B;
    G.row(0) = -B.colwise().sum();
    out.volumes[t] = vol;
  }
  return out;
}

Eigen::SparseMatrix<double> StiffnessMatrix(const TetGradients& grads, const Tetrahedra& T,
                                            int num_vertices, const Eigen::VectorXd& tet_weight) {
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(16 * T.rows());
  for (int t = 0; t < T.rows(); ++t) {
    const double w = grads.volumes[t] * (tet_weight.size() > 0 ? tet_weight[t] : 1.0);
    const Eigen::Matrix4d k = w * grads.gradients[t] * grads.gradients[t].transpose();
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) triplets.emplace_back(T(t, i), T(t, j), k(i, j));
  }
  Eigen::SparseMatrix<double> K(num_vertices, num_vertices);
  K.setFromTriplets(triplets.begin(), triplets.end());
  return K;
}

Eigen::VectorXd LumpedMass(const TetGradients& grads, const Tetrahedra& T, int num_vertices) {
  Eigen::VectorXd m = Eigen::VectorXd::Zero(num_vertices);
  for (int t = 0; t < T.rows(); ++t)
    for (int i = 0; i < 4; ++i) m[T(t, i)] += grads.volumes[t] / 4.0;
  return m;
}

}  // namespace aura
