// Gauss-Newton normal equations assembled one 3-vector residual at a time.
//
// Every residual of every energy is a weighted 3-vector r with a sparse Jacobian row block J
// (3 x n, nonzero only in a few 3-wide columns). The accumulator keeps
//   cost += w |r|^2,   g += w J^T r,   H += w J^T J   (lower triangle only)
// so that the LM step solves (H + mu D) delta = -g. Allocation-free after Resize; a
// JacobianRecorder (tests only, allocates) can capture the dense rows sqrt(w) r, sqrt(w) J.
//
// Speed: the energies write their blocks against WORLD-frame rotation increments
// omega_j = R_world_j delta_j, where a point's block is a scaled skew matrix a [l]_x and a
// translation's a scaled identity; products of such blocks cost ~15 flops instead of 54
// ([l]^T [m] = (l.m) I - m l^T). Finish() then maps H and g to the solver's increments
// (ik_variables.h) once: J_delta = J_omega T, T = blockdiag(R_world_j; I for translations).
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "core/skeleton/joints.h"

namespace aura::ik {

// One residual's Jacobian w.r.t. (omega, translations): blocks at distinct 3-aligned columns.
struct SparseRow3 {
  enum Kind : unsigned char { kSkew, kScaledIdentity, kGeneral };
  static constexpr int kMaxBlocks = 2 * (kNumJoints + 1);
  int size = 0;
  std::array<int, kMaxBlocks> col;
  std::array<Kind, kMaxBlocks> kind;
  std::array<double, kMaxBlocks> scale;              // kSkew: a; kScaledIdentity: s
  std::array<Eigen::Vector3d, kMaxBlocks> lever;     // kSkew: l (block = a [l]_x)
  std::array<Eigen::Matrix3d, kMaxBlocks> general;   // kGeneral: the block
  // Blocks whose products with each other reach H another way (InteractionMoments, by
  // moments over all constraints): Add skips the H pairs of two rigid blocks, nothing else.
  std::array<bool, kMaxBlocks> rigid;

  void Clear() { size = 0; }
  // The caller guarantees `column` is not already present (blocks never merge).
  void PushSkew(int column, double a, const Eigen::Vector3d& l, bool is_rigid = false) {
    col[size] = column;
    kind[size] = kSkew;
    scale[size] = a;
    lever[size] = l;
    rigid[size] = is_rigid;
    ++size;
  }
  void PushIdentity(int column, double s, bool is_rigid = false) {
    col[size] = column;
    kind[size] = kScaledIdentity;
    scale[size] = s;
    rigid[size] = is_rigid;
    ++size;
  }
  void PushGeneral(int column, const Eigen::Matrix3d& b) {
    col[size] = column;
    kind[size] = kGeneral;
    general[size] = b;
    rigid[size] = false;
    ++size;
  }
  Eigen::Matrix3d Dense(int i) const;  // the block as a matrix
};

// Dense copy of all weighted residuals and Jacobian rows (solver increments), for tests.
struct JacobianRecorder {
  std::vector<double> residuals;         // sqrt(w) r, 3 per residual
  std::vector<Eigen::RowVectorXd> rows;  // sqrt(w) J, one row per scalar residual
};

class NormalEquations {
 public:
  // Sizes H (n x n), g (n) and the block map; allocates only when n changes.
  void Resize(int n);
  // Zeroes cost, g and H. with_jacobian = false: only costs are accumulated.
  // block_rotation: 3 x n, block k = R_world of the joint of column block k (identity for a
  // translation); needed by Finish and the recorder, ignored without Jacobian.
  void Begin(bool with_jacobian);
  Eigen::Matrix<double, 3, Eigen::Dynamic>& block_rotation() { return block_rotation_; }
  // Adds one residual (J w.r.t. omega); returns its cost w |r|^2. H gets every block pair
  // but those of two rigid blocks (SparseRow3::rigid), which the caller adds itself.
  double Add(const Eigen::Vector3d& r, double w, const SparseRow3& row);
  // Maps H and g from omega to the solver's increments delta.
  void Finish();

  bool with_jacobian() const { return with_jacobian_; }
  void set_recorder(JacobianRecorder* recorder) { recorder_ = recorder; }

  Eigen::MatrixXd H;  // n x n, lower triangle valid
  Eigen::VectorXd g;  // n
  double cost = 0;

 private:
  bool with_jacobian_ = true;
  JacobianRecorder* recorder_ = nullptr;
  Eigen::Matrix<double, 3, Eigen::Dynamic> block_rotation_;
};

}  // namespace aura::ik
