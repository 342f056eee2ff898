// Sparse linear-blend-skinning weights: at most four influences per vertex.
#pragma once

#include <string>

#include <Eigen/Core>

#include "core/common/types.h"

namespace aura {

struct SkinWeights {
  static constexpr int kMaxInfluences = 4;
  // #V x 4 joint indices (0..51); unused slots have weight 0 and joint 0.
  Eigen::Matrix<int, Eigen::Dynamic, kMaxInfluences, Eigen::RowMajor> joints;
  // #V x 4 weights, each in [0, 1], summing to 1 per vertex, sorted decreasing.
  Eigen::Matrix<double, Eigen::Dynamic, kMaxInfluences, Eigen::RowMajor> weights;

  int NumVertices() const { return static_cast<int>(joints.rows()); }
  void Resize(int num_vertices);
  // The joint with the largest weight at `vertex`.
  int DominantJoint(int vertex) const { return joints(vertex, 0); }
};

// Keeps the `kMaxInfluences` largest of a dense #V x 52 weight matrix (clamped to [0, 1]),
// renormalised to sum to 1, sorted by decreasing weight.
SkinWeights SparsifyWeights(const Eigen::MatrixXd& dense_weights);

// Checks the invariants listed on SkinWeights; returns "" or a description of the first
// violation found (vertex, value).
std::string ValidateSkinWeights(const SkinWeights& w, double tolerance = 1e-9);

}  // namespace aura
