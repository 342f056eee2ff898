// A small dense Levenberg-Marquardt loop on the normal equations (paper section 6: "solved by
// the Levenberg-Marquardt algorithm"):
//   (J^T J + mu D) delta = -J^T r,  D = clamp(diag(J^T J), min_diagonal, max_diagonal),
// solved with a preallocated Cholesky (Eigen::LLT, lower triangle); mu updated with Nielsen's
// rule on the gain ratio rho = actual / predicted decrease.
//
// Why our own loop and not ceres::TinySolver: TinySolver takes the dense residual Jacobian
// (#residuals x n, ~1900 x 318 at 500 constraints: 4.8 MB to fill per iteration) and forms
// J^T J with a dense product; that product alone measured ~30 ms CPU here (Eigen, -O2,
// 1900 x 318), against ~0.8 ms for our whole linearisation, which accumulates J^T J block by
// block from the sparse rows (each residual touches only its influences' joint chains) with
// closed-form skew products. The factorisation is the same size either way (TinySolver
// defaults to LDLT, which measured slower than LLT at n = 318).
//
// The one Levenberg-Marquardt loop of the engine: the two-character IK runs it on its
// NormalEquations, the joint-position fit (core/motion/joint_position_fit.h) on a dense J^T J.
//
// Equations: any type with members H (Eigen::MatrixXd, n x n; only the lower triangle is read)
// and g (Eigen::VectorXd, n), e.g. NormalEquations. The cost is sum |r|^2 (no factor 1/2),
// H = J^T J and g = J^T r, so the predicted decrease of a step is -delta.g + mu delta.D delta.
// Problem concept (all allocation-free):
//   double Linearize(Equations* ne);                 cost, H (lower), g at the current state
//   double TrialCost(const Eigen::VectorXd& delta);  cost at state (+) delta, kept as trial
//   void AcceptTrial();                              state <- trial
#pragma once

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "core/ik/ik_types.h"

namespace aura::ik {

struct LmWorkspace {
  Eigen::VectorXd h_diagonal, D, delta;
  Eigen::LLT<Eigen::MatrixXd, Eigen::Lower> llt;
  void Resize(int n) {
    if (delta.size() == n) return;
    h_diagonal.resize(n);
    D.resize(n);
    delta.resize(n);
    // Sizes the factor's storage once. Factoring I (rather than assigning LLT(n)) also sets
    // its status: an LLT that was never computed holds an uninitialised status, which copying
    // it reads (UndefinedBehaviorSanitizer: invalid enum load).
    llt.compute(Eigen::MatrixXd::Identity(n, n));
  }
};

struct LmResult {
  int iterations = 0, accepted_steps = 0;
  double initial_cost = 0, final_cost = 0;
  IkTermination termination = IkTermination::kMaxIterations;
};

template <class Problem, class Equations>
LmResult SolveLevenbergMarquardt(const LmOptions& o, Problem* problem, Equations* ne,
                                 LmWorkspace* ws) {
  LmResult result;
  double cost = problem->Linearize(ne);
  result.initial_cost = cost;
  double mu = o.initial_mu, nu = 2;
  bool linearized = true;
  while (true) {
    if (!linearized) {
      if (result.iterations >= o.max_iterations) break;  // no use for a new linearisation
      cost = problem->Linearize(ne);
      linearized = true;
    }
    if (cost <= o.cost_tolerance) {
      result.termination = IkTermination::kCost;
      break;
    }
    if (ne->g.template lpNorm<Eigen::Infinity>() <= o.gradient_tolerance) {
      result.termination = IkTermination::kGradient;
      break;
    }
    if (result.iterations >= o.max_iterations) break;  // kMaxIterations
    ++result.iterations;
    ws->h_diagonal = ne->H.diagonal();
    ws->D = ws->h_diagonal.cwiseMax(o.min_diagonal).cwiseMin(o.max_diagonal);
    ne->H.diagonal() = ws->h_diagonal + mu * ws->D;
    ws->llt.compute(ne->H);
    ne->H.diagonal() = ws->h_diagonal;
    if (ws->llt.info() != Eigen::Success) {
      mu *= nu;
      nu *= 2;
      continue;
    }
    ws->delta = -ne->g;
    ws->llt.solveInPlace(ws->delta);
    if (ws->delta.norm() <= o.step_tolerance) {
      result.termination = IkTermination::kStep;
      break;
    }
    const double new_cost = problem->TrialCost(ws->delta);
    const double predicted =
        -ws->delta.dot(ne->g) + mu * ws->delta.dot(ws->D.cwiseProduct(ws->delta));
    const double rho = (cost - new_cost) / predicted;
    if (std::isfinite(new_cost) && predicted > 0 && rho > 0) {
      problem->AcceptTrial();
      ++result.accepted_steps;
      const double decrease = cost - new_cost;
      const double previous = cost;
      cost = new_cost;
      linearized = false;
      mu *= std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * rho - 1.0, 3));
      nu = 2;
      if (decrease <= o.function_tolerance * previous) {
        result.termination = IkTermination::kFunction;
        break;
      }
    } else {
      mu *= nu;
      nu *= 2;
    }
  }
  result.final_cost = cost;
  return result;
}

}  // namespace aura::ik
