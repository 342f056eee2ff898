#include "core/aura/aura_weights.h"

#include <chrono>
#include <vector>

#include <Eigen/SparseCholesky>

#include "core/aura/body_parts.h"
#include "core/aura/tet_fem.h"
#include "core/skeleton/joints.h"

namespace aura {

absl::StatusOr<SkinWeights> ComputeAuraWeights(const Vertices& V, const Tetrahedra& T, int ns,
                                               const SkinWeights& skin_weights,
                                               AuraWeightsReport* report) {
  const auto start = std::chrono::steady_clock::now();
  const int nv = static_cast<int>(V.rows()), nf = nv - ns;
  if (skin_weights.NumVertices() != ns || ns <= 0 || nf <= 0)
    return absl::InvalidArgumentError(
        "ComputeAuraWeights: need one skin weight row per skin vertex");
  const absl::StatusOr<TetGradients> grads_or = ComputeTetGradients(V, T);
  if (!grads_or.ok()) return grads_or.status();
  const TetGradients& grads = *grads_or;
  const Eigen::SparseMatrix<double> K = StiffnessMatrix(grads, T, nv);
  const Eigen::VectorXd m = LumpedMass(grads, T, nv);
  // Q = K M^-1 K over ALL vertices: the skin rows of M^-1 stay in the product, which is what
  // makes the outer boundary a natural (not a Dirichlet) boundary.
  const Eigen::SparseMatrix<double> Q = K * m.cwiseInverse().asDiagonal() * K;
  const Eigen::SparseMatrix<double> Q_ff = Q.bottomRightCorner(nf, nf);
  const Eigen::SparseMatrix<double> Q_fs = Q.bottomLeftCorner(nf, ns);

  // Dense skin weights, one column per joint that appears on the skin.
  Eigen::MatrixXd skin_dense = Eigen::MatrixXd::Zero(ns, kNumJoints);
  for (int v = 0; v < ns; ++v)
    for (int k = 0; k < SkinWeights::kMaxInfluences; ++k)
      skin_dense(v, skin_weights.joints(v, k)) += skin_weights.weights(v, k);
  std::vector<int> used;
  for (int j = 0; j < kNumJoints; ++j)
    if (skin_dense.col(j).maxCoeff() > 0) used.push_back(j);
  Eigen::MatrixXd bc(ns, used.size());
  for (size_t c = 0; c < used.size(); ++c) bc.col(c) = skin_dense.col(used[c]);

  // A tiny diagonal shift keeps the factorisation defined where the FEM operator is only
  // semi-definite numerically (sub-millimetre tets of a fine scanned skin, or a free vertex no
  // tet uses); relative 1e-12, it changes no weight measurably.
  Eigen::SparseMatrix<double> Q_reg = Q_ff;
  const double shift = 1e-12 * Q_ff.diagonal().cwiseAbs().mean();
  for (int i = 0; i < nf; ++i) Q_reg.coeffRef(i, i) += shift;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(Q_reg);
  if (solver.info() != Eigen::Success)
    return absl::InternalError("ComputeAuraWeights: bi-Laplacian factorisation failed");
  const Eigen::MatrixXd rhs = -(Q_fs * bc);
  const Eigen::MatrixXd free_w = solver.solve(rhs);

  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(nf, kNumJoints);
  double overshoot = 0;
  for (size_t c = 0; c < used.size(); ++c) {
    dense.col(used[c]) = free_w.col(c);
    overshoot = std::max({overshoot, -free_w.col(c).minCoeff(), free_w.col(c).maxCoeff() - 1});
  }
  // Clamp to [0, 1], keep the 4 largest, renormalise (SparsifyWeights does all three).
  const SkinWeights free_sparse = SparsifyWeights(dense);
  SkinWeights out;
  out.Resize(nv);
  out.joints.topRows(ns) = skin_weights.joints;
  out.weights.topRows(ns) = skin_weights.weights;
  out.joints.bottomRows(nf) = free_sparse.joints;
  out.weights.bottomRows(nf) = free_sparse.weights;
  if (report) {
    report->num_joints_solved = static_cast<int>(used.size());
    report->max_overshoot = std::max(0.0, overshoot);
    report->seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return out;
}

absl::Status AttachAuraSkinning(const SkinWeights& skin_weights, AuraMesh* aura,
                                AuraWeightsReport* report) {
  absl::StatusOr<SkinWeights> weights =
      ComputeAuraWeights(aura->V, aura->T, aura->num_skin_vertices, skin_weights, report);
  if (!weights.ok()) return weights.status();
  aura->weights = *std::move(weights);
  aura->vertex_part = VertexParts(aura->weights);
  aura->tet_part = TetParts(aura->T, aura->vertex_part);
  return absl::OkStatus();
}

}  // namespace aura
