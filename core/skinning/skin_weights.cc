#include "core/skinning/skin_weights.h"

#include <algorithm>
#include <array>
#include <numeric>
#include <sstream>

#include "core/skeleton/joints.h"

namespace aura {

void SkinWeights::Resize(int num_vertices) {
  joints.setZero(num_vertices, kMaxInfluences);
  weights.setZero(num_vertices, kMaxInfluences);
}

SkinWeights SparsifyWeights(const Eigen::MatrixXd& dense) {
  SkinWeights out;
  out.Resize(static_cast<int>(dense.rows()));
  std::vector<int> order(dense.cols());
  for (int v = 0; v < dense.rows(); ++v) {
    std::iota(order.begin(), order.end(), 0);
    std::partial_sort(order.begin(), order.begin() + SkinWeights::kMaxInfluences, order.end(),
                      [&](int a, int b) { return dense(v, a) > dense(v, b); });
    double sum = 0;
    for (int k = 0; k < SkinWeights::kMaxInfluences; ++k) {
      const double w = std::clamp(dense(v, order[k]), 0.0, 1.0);
      out.joints(v, k) = w > 0 ? order[k] : 0;
      out.weights(v, k) = w;
      sum += w;
    }
    if (sum <= 0) {
      out.weights(v, 0) = 1;  // No influence at all: pin to the root rather than vanish.
      continue;
    }
    out.weights.row(v) /= sum;
  }
  return out;
}

std::string ValidateSkinWeights(const SkinWeights& w, double tolerance) {
  std::ostringstream err;
  for (int v = 0; v < w.NumVertices(); ++v) {
    double sum = 0;
    for (int k = 0; k < SkinWeights::kMaxInfluences; ++k) {
      const double x = w.weights(v, k);
      if (!(x >= -tolerance && x <= 1 + tolerance)) {
        err << "vertex " << v << " weight " << k << " = " << x << " outside [0, 1]";
        return err.str();
      }
      if (w.joints(v, k) < 0 || w.joints(v, k) >= kNumJoints) {
        err << "vertex " << v << " joint index " << w.joints(v, k) << " out of range";
        return err.str();
      }
      if (k > 0 && x > w.weights(v, k - 1) + tolerance) {
        err << "vertex " << v << " weights not sorted decreasing";
        return err.str();
      }
      sum += x;
    }
    if (std::abs(sum - 1) > tolerance * 10) {
      err << "vertex " << v << " weights sum to " << sum;
      return err.str();
    }
  }
  return "";
}

}  // namespace aura
