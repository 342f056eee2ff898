#include "core/aura/tet_untangle.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <ceres/gradient_problem.h>
#include <ceres/gradient_problem_solver.h>
#include <Eigen/Geometry>
#include <Eigen/LU>

namespace aura {
namespace {

// d det(F) / dF.
Eigen::Matrix3d Cofactor(const Eigen::Matrix3d& F) {
  Eigen::Matrix3d C;
  C.col(0) = F.col(1).cross(F.col(2));
  C.col(1) = F.col(2).cross(F.col(0));
  C.col(2) = F.col(0).cross(F.col(1));
  return C;
}

// chi(D) = (D + sqrt(eps^2 + D^2)) / 2, without the cancellation of the sum when D << -eps
// (folded tets): there D + r = eps^2 / (r - D).
double Chi(double D, double eps, double root) {
  return D >= 0 ? 0.5 * (D + root) : 0.5 * eps * eps / (root - D);
}

// The region's energy as a function of its free vertices' coordinates (3 per vertex).
class RegionEnergy final : public ceres::FirstOrderFunction {
 public:
  // param_of_vertex[v]: index of v's first coordinate in the parameters, -1 if v is fixed at
  // x.row(v).
  RegionEnergy(const TetGradients& rest, const Tetrahedra& T, const std::vector<int>& tets,
               const std::vector<int>& param_of_vertex, int num_params, const Vertices& x,
               double theta)
      : rest_(rest),
        T_(T),
        tets_(tets),
        param_(param_of_vertex),
        x_(x),
        theta_(theta),
        num_params_(num_params) {}
  void set_eps(double eps) { eps_ = eps; }
  int NumParameters() const override { return num_params_; }

  Eigen::Matrix3d DeformationGradient(int t, const double* p) const {
    Eigen::Matrix<double, 4, 3> X;
    for (int i = 0; i < 4; ++i) {
      const int v = T_(t, i);
      X.row(i) = param_[v] >= 0
                     ? Eigen::RowVector3d(p[param_[v]], p[param_[v] + 1], p[param_[v] + 2])
                     : Eigen::RowVector3d(x_.row(v));
    }
    return X.transpose() * rest_.gradients[t];
  }

  bool Evaluate(const double* p, double* cost, double* gradient) const override {
    double E = 0;
    if (gradient) std::fill(gradient, gradient + num_params_, 0.0);
    for (int t : tets_) {
      const Eigen::Matrix3d F = DeformationGradient(t, p);
      const double vol = rest_.volumes[t];
      Eigen::Matrix3d dF;
      E += vol * TetDistortionEnergy(F, eps_, theta_, gradient ? &dF : nullptr);
      if (!gradient) continue;
      const Eigen::Matrix3d P = vol * dF;
      // dE/dx_i = P g_i.
      const Eigen::Matrix<double, 4, 3> dX = rest_.gradients[t] * P.transpose();
      for (int i = 0; i < 4; ++i) {
        const int k = param_[T_(t, i)];
        if (k < 0) continue;
        for (int c = 0; c < 3; ++c) gradient[k + c] += dX(i, c);
      }
    }
    *cost = E;
    return std::isfinite(E);
  }

  double MinDet(const double* p) const {
    double m = std::numeric_limits<double>::infinity();
    for (int t : tets_) m = std::min(m, DeformationGradient(t, p).determinant());
    return m;
  }

 private:
  const TetGradients& rest_;
  const Tetrahedra& T_;
  const std::vector<int>& tets_;
  const std::vector<int>& param_;
  const Vertices& x_;
  const double theta_;
  const int num_params_;
  double eps_ = 1;
};

}  // namespace

double TetDistortionEnergy(const Eigen::Matrix3d& F, double eps, double theta,
                           Eigen::Matrix3d* dE_dF) {
  const double D = F.determinant();
  const double root = std::sqrt(eps * eps + D * D);
  const double chi = Chi(D, eps, root);
  const double chi_23 = std::cbrt(chi * chi);
  const double trace = F.squaredNorm();
  if (dE_dF) {
    const double dchi = chi / root;  // d chi / dD
    *dE_dF = (1 - theta) * (2 / chi_23) * F +
             ((1 - theta) * (-2.0 / 3.0) * trace / (chi_23 * chi) * dchi +
              theta * (2 * D / chi - (D * D + 1) * dchi / (chi * chi))) *
                 Cofactor(F);
  }
  return (1 - theta) * trace / chi_23 + theta * (D * D + 1) / chi;
}

UntangleReport UntangleRegion(const TetGradients& rest, const Tetrahedra& T,
                              const std::vector<std::vector<int>>& vertex_tets,
                              const std::vector<int>& free_vertices, const UntangleOptions& options,
                              Vertices* x) {
  UntangleReport report;
  std::vector<int> param(x->rows(), -1);
  std::vector<double> p;
  p.reserve(3 * free_vertices.size());
  std::vector<int> tets;
  for (int v : free_vertices) {
    param[v] = static_cast<int>(p.size());
    for (int c = 0; c < 3; ++c) p.push_back((*x)(v, c));
    tets.insert(tets.end(), vertex_tets[v].begin(), vertex_tets[v].end());
  }
  std::sort(tets.begin(), tets.end());
  tets.erase(std::unique(tets.begin(), tets.end()), tets.end());
  if (p.empty()) return report;

  auto* energy =
      new RegionEnergy(rest, T, tets, param, static_cast<int>(p.size()), *x, options.theta);
  ceres::GradientProblem problem(energy);  // takes ownership
  ceres::GradientProblemSolver::Options solver_options;
  solver_options.max_num_iterations = options.iterations_per_round;
  solver_options.logging_type = ceres::SILENT;
  solver_options.function_tolerance = 1e-9;
  solver_options.gradient_tolerance = 1e-12;

  double min_det = energy->MinDet(p.data());
  report.min_volume_ratio_before = min_det;
  // Regulariser schedule of Garanzha et al.: eps shrinks with the energy's progress, and stays
  // large enough for the most inverted tet to feel a finite pull.
  double eps = min_det > 0 ? 1e-8 : std::sqrt(1e-8 + 0.04 * min_det * min_det);
  for (; report.rounds < options.max_rounds && min_det < options.min_volume_ratio;
       ++report.rounds) {
    energy->set_eps(eps);
    double before = 0;
    energy->Evaluate(p.data(), &before, nullptr);
    ceres::GradientProblemSolver::Summary summary;
    ceres::Solve(solver_options, problem, p.data(), &summary);
    report.iterations += static_cast<int>(summary.iterations.size());
    double after = 0;
    energy->Evaluate(p.data(), &after, nullptr);
    min_det = energy->MinDet(p.data());
    const double sigma = std::max(1 - after / before, 0.1);
    const double mu = (1 - sigma) * Chi(min_det, eps, std::sqrt(eps * eps + min_det * min_det));
    eps = min_det < mu ? 2 * std::sqrt(mu * (mu - min_det)) : 1e-8;
  }
  for (int v : free_vertices)
    for (int c = 0; c < 3; ++c) (*x)(v, c) = p[param[v] + c];
  report.min_volume_ratio = min_det;
  report.untangled = min_det > 0;
  return report;
}

}  // namespace aura
