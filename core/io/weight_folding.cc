#include "core/io/weight_folding.h"

#include "core/skeleton/joints.h"

namespace aura {

std::vector<int> FoldTargets(const std::vector<int>& source_parents,
                             const std::vector<int>& canonical_of_source) {
  const int n = static_cast<int>(source_parents.size());
  std::vector<int> target(n, kPelvis);
  for (int j = 0; j < n; ++j) {
    // Walk up; the step bound guards against a cyclic parent table from a broken file.
    int a = j;
    for (int steps = 0; a >= 0 && steps <= n; ++steps) {
      if (canonical_of_source[a] >= 0) {
        target[j] = canonical_of_source[a];
        break;
      }
      a = source_parents[a];
    }
  }
  return target;
}

Eigen::MatrixXd FoldDenseWeights(const Eigen::MatrixXi& source_joints,
                                 const Eigen::MatrixXd& source_weights,
                                 const std::vector<int>& fold_target) {
  const Eigen::Index num_vertices = source_joints.rows();
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(num_vertices, kNumJoints);
  const int num_source = static_cast<int>(fold_target.size());
  for (Eigen::Index v = 0; v < num_vertices; ++v) {
    for (Eigen::Index k = 0; k < source_joints.cols(); ++k) {
      const int j = source_joints(v, k);
      const double w = source_weights(v, k);
      if (w <= 0 || j < 0 || j >= num_source) continue;
      dense(v, fold_target[j]) += w;
    }
    const double sum = dense.row(v).sum();
    if (sum > 0) dense.row(v) /= sum;
  }
  return dense;
}

std::vector<FoldedJoint> FoldedJoints(const Eigen::MatrixXi& source_joints,
                                      const Eigen::MatrixXd& source_weights,
                                      const std::vector<int>& canonical_of_source,
                                      const std::vector<int>& fold_target) {
  const int num_source = static_cast<int>(fold_target.size());
  std::vector<double> total(num_source, 0.0);
  for (Eigen::Index v = 0; v < source_joints.rows(); ++v) {
    for (Eigen::Index k = 0; k < source_joints.cols(); ++k) {
      const int j = source_joints(v, k);
      if (j >= 0 && j < num_source && source_weights(v, k) > 0) total[j] += source_weights(v, k);
    }
  }
  std::vector<FoldedJoint> out;
  for (int j = 0; j < num_source; ++j) {
    if (canonical_of_source[j] < 0 && total[j] > 0) out.push_back({j, fold_target[j], total[j]});
  }
  return out;
}

}  // namespace aura
