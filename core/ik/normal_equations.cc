#include "core/ik/normal_equations.h"

#include <cmath>

#include "core/ik/so3.h"

namespace aura::ik {
namespace {

// block (3x3 of a column-major matrix with leading dimension n) += c [v]_x.
inline void AddSkew(double* block, Eigen::Index n, double c, const Eigen::Vector3d& v) {
  block[1] += c * v.z();
  block[2] -= c * v.y();
  block[n] -= c * v.z();
  block[n + 2] += c * v.x();
  block[2 * n] += c * v.y();
  block[2 * n + 1] -= c * v.x();
}

// block += c (a [l]_x)^T (b [m]_x) / (a b) = c ((l.m) I - m l^T).
inline void AddSkewSkew(double* block, Eigen::Index n, double c, const Eigen::Vector3d& l,
                        const Eigen::Vector3d& m) {
  const double lm = c * l.dot(m);
  for (int k = 0; k < 3; ++k) {  // column k: -(m l^T)(:, k) = -m l(k)
    double* col = block + k * n;
    const double lk = c * l(k);
    col[0] -= m(0) * lk;
    col[1] -= m(1) * lk;
    col[2] -= m(2) * lk;
    col[k] += lm;
  }
}

}  // namespace

Eigen::Matrix3d SparseRow3::Dense(int i) const {
  switch (kind[i]) {
    case kSkew: return scale[i] * Skew(lever[i]);
    case kScaledIdentity: return scale[i] * Eigen::Matrix3d::Identity();
    default: return general[i];
  }
}

void NormalEquations::Resize(int n) {
  if (H.rows() != n) H.resize(n, n);
  if (g.size() != n) g.resize(n);
  if (block_rotation_.cols() != n) block_rotation_.resize(3, n);
}

void NormalEquations::Begin(bool with_jacobian) {
  with_jacobian_ = with_jacobian;
  cost = 0;
  if (with_jacobian_) {
    H.setZero();
    g.setZero();
  }
}

double NormalEquations::Add(const Eigen::Vector3d& r_in, double w, const SparseRow3& row) {
  const double c = w * r_in.squaredNorm();
  cost += c;
  if (!with_jacobian_ || w == 0) return c;
  // g += J^T (w r), H += w J^T J: the blocks themselves stay unscaled.
  const Eigen::Vector3d wr = w * r_in;
  for (int a = 0; a < row.size; ++a) {
    const int ca = row.col[a];
    switch (row.kind[a]) {
      case SparseRow3::kSkew:  // (s [l])^T wr = -s l x wr
        g.segment<3>(ca) -= row.scale[a] * row.lever[a].cross(wr);
        break;
      case SparseRow3::kScaledIdentity:
        g.segment<3>(ca) += row.scale[a] * wr;
        break;
      default:
        g.segment<3>(ca).noalias() += row.general[a].transpose() * wr;
    }
  }
  // Blocks by decreasing column, so that block pairs (a, b >= a) are the lower triangle.
  std::array<int, SparseRow3::kMaxBlocks> order;
  for (int i = 0; i < row.size; ++i) {
    int k = i;
    for (; k > 0 && row.col[order[k - 1]] < row.col[i]; --k) order[k] = order[k - 1];
    order[k] = i;
  }
  const Eigen::Index n = H.rows();
  double* h = H.data();
  for (int ia = 0; ia < row.size; ++ia) {
    const int a = order[ia];
    const int ca = row.col[a];
    const SparseRow3::Kind ka = row.kind[a];
    const double wsa = w * row.scale[a];
    const bool rigid_a = row.rigid[a];
    for (int ib = ia; ib < row.size; ++ib) {
      const int b = order[ib];
      if (rigid_a && row.rigid[b]) continue;
      const SparseRow3::Kind kb = row.kind[b];
      double* block = h + static_cast<Eigen::Index>(row.col[b]) * n + ca;  // column-major
      const double ab = wsa * row.scale[b];
      if (ka == SparseRow3::kSkew && kb == SparseRow3::kSkew) {
        AddSkewSkew(block, n, ab, row.lever[a], row.lever[b]);
      } else if (ka == SparseRow3::kSkew && kb == SparseRow3::kScaledIdentity) {
        AddSkew(block, n, -ab, row.lever[a]);  // (sa [l])^T (sb I) = -sa sb [l]
      } else if (ka == SparseRow3::kScaledIdentity && kb == SparseRow3::kSkew) {
        AddSkew(block, n, ab, row.lever[b]);
      } else if (ka == SparseRow3::kScaledIdentity && kb == SparseRow3::kScaledIdentity) {
        block[0] += ab;
        block[n + 1] += ab;
        block[2 * n + 2] += ab;
      } else {
        H.block<3, 3>(ca, row.col[b]).noalias() += w * (row.Dense(a).transpose() * row.Dense(b));
      }
    }
  }
  if (recorder_ != nullptr) {
    const int n = static_cast<int>(g.size());
    const double s = std::sqrt(w);
    for (int i = 0; i < 3; ++i) {
      recorder_->residuals.push_back(s * r_in(i));
      Eigen::RowVectorXd dense = Eigen::RowVectorXd::Zero(n);
      for (int a = 0; a < row.size; ++a) {
        const int ca = row.col[a];
        dense.segment<3>(ca) = s * (row.Dense(a) * block_rotation_.middleCols<3>(ca)).row(i);
      }
      recorder_->rows.push_back(dense);
    }
  }
  return c;
}

void NormalEquations::Finish() {
  if (!with_jacobian_) return;
  const int blocks = static_cast<int>(g.size()) / 3;
  for (int a = 0; a < blocks; ++a) {
    const Eigen::Matrix3d Ta = block_rotation_.middleCols<3>(3 * a);
    g.segment<3>(3 * a) = (Ta.transpose() * g.segment<3>(3 * a)).eval();
    for (int b = 0; b <= a; ++b) {
      const Eigen::Matrix3d Tb = block_rotation_.middleCols<3>(3 * b);
      const Eigen::Matrix3d Hab = H.block<3, 3>(3 * a, 3 * b);
      H.block<3, 3>(3 * a, 3 * b).noalias() = Ta.transpose() * Hab * Tb;
    }
  }
}

}  // namespace aura::ik
