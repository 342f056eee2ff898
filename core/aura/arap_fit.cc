#include "core/aura/arap_fit.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <sstream>
#include <utility>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <tbb/parallel_for.h>

#include "core/aura/tet_untangle.h"
#include "core/geometry/tetrahedron.h"

namespace aura {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;
using Solver = Eigen::SimplicialLDLT<SparseMatrix>;

double SignedVolumeOf(const Vertices& x, const Tetrahedra& T, int t) {
  return SignedVolume(x.row(T(t, 0)), x.row(T(t, 1)), x.row(T(t, 2)), x.row(T(t, 3)));
}

// Closest rotation to F (polar decomposition), det = +1 even when F is inverted.
Eigen::Matrix3d ClosestRotation(const Eigen::Matrix3d& F) {
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(F, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d U = svd.matrixU();
  const Eigen::Matrix3d& Vm = svd.matrixV();
  if ((U * Vm.transpose()).determinant() < 0) U.col(2) *= -1;
  return U * Vm.transpose();
}

}  // namespace

absl::StatusOr<ArapFitter> ArapFitter::Create(const AuraMesh& aura) {
  if (aura.num_skin_vertices <= 0 || aura.num_skin_vertices >= aura.V.rows())
    return absl::InvalidArgumentError("ArapFitter: need 0 < num_skin_vertices < #V");
  absl::StatusOr<TetGradients> grads = ComputeTetGradients(aura.V, aura.T);
  if (!grads.ok()) return grads.status();
  ArapFitter f;
  f.rest_ = aura.V;
  f.T_ = aura.T;
  f.num_fixed_ = aura.num_skin_vertices;
  f.grads_ = *std::move(grads);
  f.vertex_tets_ = TetsAroundVertices(f.T_, f.num_vertices());
  f.solver_ = std::make_shared<Solver>();
  f.solver_->compute(f.FreeBlock(Eigen::VectorXd::Ones(f.T_.rows()), &f.K_fs_));
  if (f.solver_->info() != Eigen::Success)
    return absl::InternalError(
        "ArapFitter: the pinned stiffness matrix is not positive definite "
        "(a free vertex not connected to the skin?)");
  return f;
}

SparseMatrix ArapFitter::FreeBlock(const Eigen::VectorXd& w, SparseMatrix* K_fs) const {
  const SparseMatrix K = StiffnessMatrix(grads_, T_, num_vertices(), w);
  const int nf = num_vertices() - num_fixed_;
  *K_fs = K.bottomLeftCorner(nf, num_fixed_);
  return K.bottomRightCorner(nf, nf);
}

int ArapFitter::Iterate(const Solver& solver, const SparseMatrix& K_fs, const Eigen::VectorXd& w,
                        const ArapOptions& options, int max_iterations, Vertices* x,
                        double* last_step) const {
  const int nv = num_vertices(), nf = nv - num_fixed_;
  std::vector<Eigen::Matrix3d> R(T_.rows());
  Eigen::MatrixXd b(nv, 3), rhs(nf, 3);
  // The pinned part of the right-hand side does not change between iterations.
  const Eigen::MatrixXd pinned = K_fs * x->topRows(num_fixed_);
  int it = 0;
  for (; it < max_iterations; ++it) {
    // Local step: the best rotation of every tet for the current positions.
    tbb::parallel_for(0, static_cast<int>(T_.rows()), [&](int t) {
      Eigen::Matrix<double, 4, 3> X;
      for (int i = 0; i < 4; ++i) X.row(i) = x->row(T_(t, i));
      R[t] = ClosestRotation(X.transpose() * grads_.gradients[t]);
    });
    // Global step: K x = sum_t w_t vol_t G_t R_t^T, solved for the free rows.
    b.setZero();
    for (int t = 0; t < T_.rows(); ++t) {
      const Eigen::Matrix<double, 4, 3> c =
          (w[t] * grads_.volumes[t]) * grads_.gradients[t] * R[t].transpose();
      for (int i = 0; i < 4; ++i) b.row(T_(t, i)) += c.row(i);
    }
    rhs = b.bottomRows(nf) - pinned;
    const Eigen::MatrixXd xf = solver.solve(rhs);
    *last_step = (xf - x->bottomRows(nf)).rowwise().norm().maxCoeff();
    x->bottomRows(nf) = xf;
    if (*last_step < options.tolerance_m) {
      ++it;
      break;
    }
  }
  return it;
}

int ArapFitter::Untangle(const std::vector<int>& bad, int sweeps, Vertices* x_ptr) const {
  Vertices& x = *x_ptr;
  // Vertices to move: free vertices of the bad tets' vertex stars (room to open a tet whose
  // only free vertex is hemmed in).
  std::vector<char> in_set(num_vertices(), 0);
  std::vector<int> verts;
  auto take = [&](int v) {
    if (v >= num_fixed_ && !in_set[v]) in_set[v] = 1, verts.push_back(v);
  };
  for (int t : bad)
    for (int i = 0; i < 4; ++i)
      for (int u : vertex_tets_[T_(t, i)])
        for (int k = 0; k < 4; ++k) take(T_(u, k));
  // ... and one ring further, for tets whose free vertices are hemmed in by pinned ones.
  const size_t first_ring = verts.size();
  for (size_t n = 0; n < first_ring; ++n)
    for (int u : vertex_tets_[verts[n]])
      for (int k = 0; k < 4; ++k) take(T_(u, k));
  std::sort(verts.begin(), verts.end());
  constexpr double kBeta = 40;       // soft-min sharpness (g is ~1 for a rest-shaped tet)
  constexpr double kEnough = 0.2;    // stop once every tet of the ring has 20% of its volume
  std::vector<char> moved_flag(num_vertices(), 0);
  int moved = 0;
  std::vector<Eigen::Vector3d> a;  // g_t(p) = a_t . p + b_t
  std::vector<double> b;
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    bool any = false;
    for (int v : verts) {
      const std::vector<int>& ring = vertex_tets_[v];
      a.resize(ring.size());
      b.resize(ring.size());
      double shortest = std::numeric_limits<double>::infinity();
      const Eigen::Vector3d p0 = x.row(v).transpose();
      for (size_t r = 0; r < ring.size(); ++r) {
        const int t = ring[r];
        Eigen::Vector3d q[4];
        int iv = 0;
        for (int i = 0; i < 4; ++i) {
          q[i] = x.row(T_(t, i)).transpose();
          if (T_(t, i) == v) iv = i;
          else shortest = std::min(shortest, (q[i] - p0).norm());
        }
        // Linear in q[iv]: exact differences give the gradient.
        const double inv = 1.0 / grads_.volumes[t];
        const double g0 = SignedVolume(q[0], q[1], q[2], q[3]) * inv;
        for (int k = 0; k < 3; ++k) {
          Eigen::Vector3d qk[4] = {q[0], q[1], q[2], q[3]};
          qk[iv][k] += 1.0;
          a[r][k] = SignedVolume(qk[0], qk[1], qk[2], qk[3]) * inv - g0;
        }
        b[r] = g0 - a[r].dot(p0);
      }
      auto true_min = [&](const Eigen::Vector3d& p) {
        double m = std::numeric_limits<double>::infinity();
        for (size_t r = 0; r < ring.size(); ++r) m = std::min(m, a[r].dot(p) + b[r]);
        return m;
      };
      Eigen::Vector3d p = p0;
      double m = true_min(p);
      if (m >= kEnough) continue;
      for (int it = 0; it < 30 && m < kEnough; ++it) {
        // Soft minimum F = -1/beta log sum exp(-beta g): gradient sum w a, Hessian
        // -beta (sum w a a^T - grad grad^T) with softmax weights w.
        double wsum = 0;
        Eigen::Vector3d grad = Eigen::Vector3d::Zero();
        Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
        for (size_t r = 0; r < ring.size(); ++r) {
          const double w = std::exp(-kBeta * (a[r].dot(p) + b[r] - m));
          wsum += w;
          grad += w * a[r];
          S += w * a[r] * a[r].transpose();
        }
        grad /= wsum;
        S /= wsum;
        Eigen::Matrix3d A = kBeta * (S - grad * grad.transpose());
        A += (1e-6 * A.trace() + 1e-12) * Eigen::Matrix3d::Identity();
        Eigen::Vector3d step = A.ldlt().solve(grad);
        const double cap = 0.3 * shortest;
        if (!step.allFinite()) step = grad;
        if (step.norm() > cap) step *= cap / step.norm();
        bool improved = false;
        for (int ls = 0; ls < 12 && !improved; ++ls, step *= 0.5) {
          const double mn = true_min(p + step);
          if (mn > m) p += step, m = mn, improved = true;
        }
        if (!improved) break;
      }
      if (p != p0) {
        x.row(v) = p.transpose();
        any = true;
        if (!moved_flag[v]) moved_flag[v] = 1, ++moved;
      }
    }
    if (!any) break;
  }
  return moved;
}

std::vector<int> ArapFitter::FreeVerticesAround(const std::vector<int>& tets, int rings) const {
  std::vector<char> seen(num_vertices(), 0);
  std::vector<int> frontier;
  for (int t : tets)
    for (int i = 0; i < 4; ++i)
      if (!seen[T_(t, i)]) seen[T_(t, i)] = 1, frontier.push_back(T_(t, i));
  for (int r = 0; r < rings; ++r) {
    std::vector<int> next;
    for (int v : frontier)
      for (int t : vertex_tets_[v])
        for (int i = 0; i < 4; ++i)
          if (!seen[T_(t, i)]) seen[T_(t, i)] = 1, next.push_back(T_(t, i));
    frontier = std::move(next);
  }
  std::vector<int> out;
  for (int v = num_fixed_; v < num_vertices(); ++v)
    if (seen[v]) out.push_back(v);
  return out;
}

absl::Status ArapFitter::Fit(const Vertices& skin, const ArapOptions& options, Vertices* out,
                             ArapReport* report) const {
  const auto start = std::chrono::steady_clock::now();
  if (skin.rows() != num_fixed_)
    return absl::InvalidArgumentError("FitAura: character skin has " + std::to_string(skin.rows()) +
                                      " vertices, the template " + std::to_string(num_fixed_));
  const int nf = num_vertices() - num_fixed_;
  ArapReport rep;
  // Initial guess: harmonic interpolation of the skin displacements, K_ff u_f = -K_fs u_s,
  // which is also the first global step with every R_t = I.
  Vertices& x = *out;
  x.resize(num_vertices(), 3);
  x.topRows(num_fixed_) = skin;
  const Eigen::MatrixXd u_s = skin - rest_.topRows(num_fixed_);
  x.bottomRows(nf) = rest_.bottomRows(nf) - solver_->solve(K_fs_ * u_s);
  rep.iterations = Iterate(*solver_, K_fs_, Eigen::VectorXd::Ones(T_.rows()), options,
                           options.max_iterations, &x, &rep.last_step_m);
  return Finish(options, /*repair=*/false, start, &x, std::move(rep), report);
}

absl::Status ArapFitter::Repair(const ArapOptions& options, Vertices* x, ArapReport* report) const {
  const auto start = std::chrono::steady_clock::now();
  if (x->rows() != num_vertices())
    return absl::InvalidArgumentError("FitAura: the fit to repair has " +
                                      std::to_string(x->rows()) + " vertices, the template aura " +
                                      std::to_string(num_vertices()));
  return Finish(options, /*repair=*/true, start, x, ArapReport{}, report);
}

absl::Status ArapFitter::Finish(const ArapOptions& options, bool repair,
                                std::chrono::steady_clock::time_point start, Vertices* x_ptr,
                                ArapReport rep, ArapReport* report) const {
  Vertices& x = *x_ptr;
  const int nf = num_vertices() - num_fixed_;
  Eigen::VectorXd w = Eigen::VectorXd::Ones(T_.rows());
  auto min_volume = [&](std::vector<int>* bad) {
    double m = std::numeric_limits<double>::infinity();
    for (int t = 0; t < T_.rows(); ++t) {
      const double v = SignedVolumeOf(x, T_, t);
      m = std::min(m, v);
      // After ARAP iterations the nearly collapsed tets are worked on too; a repair keeps all
      // but the folded ones as they are.
      if (bad && (v <= options.min_tet_volume_m3 || (!repair && v < 0.05 * grads_.volumes[t])))
        bad->push_back(t);
    }
    return m;
  };
  std::vector<int> bad;
  rep.min_signed_volume_m3 = min_volume(&bad);
  // Fallback 1: local untangling of the free vertices around the (nearly) collapsed tets.
  const auto untangle = [&] {
    if (bad.empty()) return;
    rep.untangled_vertices += Untangle(bad, options.untangle_sweeps, &x);
    bad.clear();
    rep.min_signed_volume_m3 = min_volume(&bad);
  };
  untangle();
  // Fallback 2: stiffen the tets that (nearly) collapsed and those around them, so the
  // rotation fit of the neighbourhood keeps them open, iterate again, untangle again.
  while (!repair && rep.min_signed_volume_m3 <= options.min_tet_volume_m3 &&
         rep.repair_rounds < options.max_repair_rounds) {
    ++rep.repair_rounds;
    std::vector<char> near(num_vertices(), 0);
    for (int t : bad)
      for (int i = 0; i < 4; ++i) near[T_(t, i)] = 1;
    for (int t = 0; t < T_.rows(); ++t)
      if (near[T_(t, 0)] || near[T_(t, 1)] || near[T_(t, 2)] || near[T_(t, 3)]) w[t] *= 10;
    SparseMatrix K_fs;
    Solver solver(FreeBlock(w, &K_fs));
    if (solver.info() != Eigen::Success)
      return absl::InternalError("FitAura: refactorisation failed");
    rep.iterations +=
        Iterate(solver, K_fs, w, options, 2 * options.max_iterations, &x, &rep.last_step_m);
    bad.clear();
    rep.min_signed_volume_m3 = min_volume(&bad);
    untangle();
  }
  // Fallback 3: every free vertex near what is still bad moves at once.
  if (rep.min_signed_volume_m3 <= options.min_tet_volume_m3 && options.global_untangle_rings > 0) {
    const std::vector<int> verts = FreeVerticesAround(bad, options.global_untangle_rings);
    if (verts.size() <= options.max_global_untangle_fraction * nf) {
      rep.globally_untangled_vertices = static_cast<int>(verts.size());
      UntangleRegion(grads_, T_, vertex_tets_, verts, UntangleOptions{}, &x);
      bad.clear();
      rep.min_signed_volume_m3 = min_volume(&bad);
    }
  }
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const bool failed = rep.min_signed_volume_m3 <= options.min_tet_volume_m3;
  // What the fit could not keep: the tets at or below the bound (the ones merely under 5% of
  // their rest volume were only where the fallbacks looked).
  if (failed) {
    for (int t : bad)
      if (SignedVolumeOf(x, T_, t) <= options.min_tet_volume_m3) rep.bad_tets.push_back(t);
  }
  if (report) *report = rep;
  if (failed) {
    std::ostringstream msg;
    int pinned_only = 0;
    for (int t : rep.bad_tets)
      pinned_only += T_(t, 0) < num_fixed_ && T_(t, 1) < num_fixed_ && T_(t, 2) < num_fixed_ &&
                     T_(t, 3) < num_fixed_;
    if (pinned_only > 0)
      msg << "FitAura: " << pinned_only << " of the bad tets have all four vertices on the skin "
          << "(no free vertex to move); ";
    // Where they are, so the user can see which region of the two skins differs too much.
    Eigen::AlignedBox3d where;
    for (int t : rep.bad_tets)
      for (int i = 0; i < 4; ++i) where.extend(x.row(T_(t, i)).transpose());
    msg << "FitAura: " << rep.bad_tets.size() << " tets at or below the volume bound "
        << options.min_tet_volume_m3 << " m^3 (min " << rep.min_signed_volume_m3 << ") after "
        << rep.repair_rounds << " repair rounds, within x [" << where.min().x() << ", "
        << where.max().x() << "], y [" << where.min().y() << ", " << where.max().y() << "], z ["
        << where.min().z() << ", " << where.max().z() << "] m; the character's skin is probably "
        << "too far from the template's (or self-intersecting)";
    return absl::FailedPreconditionError(msg.str());
  }
  return absl::OkStatus();
}

absl::StatusOr<Vertices> FitAuraToSkin(const AuraMesh& template_aura,
                                       const Vertices& character_skin, const ArapOptions& options) {
  absl::StatusOr<ArapFitter> fitter = ArapFitter::Create(template_aura);
  if (!fitter.ok()) return fitter.status();
  Vertices out;
  if (absl::Status s = fitter->Fit(character_skin, options, &out); !s.ok()) return s;
  return out;
}

}  // namespace aura
