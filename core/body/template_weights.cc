#include "core/body/template_weights.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <tbb/parallel_for.h>

#include "core/skeleton/joints.h"

namespace aura {
namespace {

// -1 right, +1 left, 0 midline (by name, which is how SMPL-H marks sides).
int Side(int j) {
  if (kJointNames[j].starts_with("left_")) return 1;
  if (kJointNames[j].starts_with("right_")) return -1;
  return 0;
}
bool IsFingerJoint(int j) { return j >= kLeftIndex1; }
int FingerChain(int j) { return IsFingerJoint(j) ? (j - kLeftIndex1) / 3 : -1; }

int TreeDistance(int a, int b) {
  // Depths are small (<= 8); walk both up to the common ancestor.
  auto depth = [](int j) {
    int d = 0;
    while (kJointParents[j] >= 0) j = kJointParents[j], ++d;
    return d;
  };
  int da = depth(a), db = depth(b), n = 0;
  while (da > db) a = kJointParents[a], --da, ++n;
  while (db > da) b = kJointParents[b], --db, ++n;
  while (a != b) a = kJointParents[a], b = kJointParents[b], n += 2;
  return n;
}

// May joint j share a vertex whose nearest primitive belongs to `dominant`?
bool MayInfluence(int j, int dominant) {
  if (j == dominant) return true;
  if (TreeDistance(j, dominant) > 2) return false;
  if (Side(j) * Side(dominant) < 0) return false;
  const int cj = FingerChain(j), cd = FingerChain(dominant);
  return !(cj >= 0 && cd >= 0 && cj != cd);
}

}  // namespace

SkinWeights ComputeTemplateWeights(const TriMesh& skin, const ImplicitBody& body,
                                   int smoothing_iterations) {
  const int nv = static_cast<int>(skin.V.rows());
  Eigen::MatrixXd W = Eigen::MatrixXd::Zero(nv, kNumJoints);
  tbb::parallel_for(0, nv, [&](int v) {
    const Eigen::Vector3d p = skin.V.row(v).transpose();
    std::array<double, kNumJoints> d;
    body.JointDistances(p, &d);
    const int dominant = static_cast<int>(std::min_element(d.begin(), d.end()) - d.begin());
    const double falloff = 0.035 * body.RelativeEdgeLength(p);
    for (int j = 0; j < kNumJoints; ++j) {
      if (!std::isfinite(d[j]) || !MayInfluence(j, dominant)) continue;
      const double t = (d[j] - d[dominant]) / falloff;
      if (t < 3) W(v, j) = std::exp(-t * t);
    }
    W.row(v) /= W.row(v).sum();
  });

  // Diffusion along mesh edges (Jacobi, half-step toward the neighbour mean). Joint sets of
  // neighbours never cross the finger gaps because those are not connected by edges.
  std::vector<std::vector<int>> nbr(nv);
  for (int f = 0; f < skin.F.rows(); ++f)
    for (int i = 0; i < 3; ++i) nbr[skin.F(f, i)].push_back(skin.F(f, (i + 1) % 3));
  for (auto& n : nbr) {
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
  }
  Eigen::MatrixXd next(nv, kNumJoints);
  for (int it = 0; it < smoothing_iterations; ++it) {
    tbb::parallel_for(0, nv, [&](int v) {
      Eigen::RowVectorXd mean = Eigen::RowVectorXd::Zero(kNumJoints);
      for (int u : nbr[v]) mean += W.row(u);
      next.row(v) = 0.5 * W.row(v) + 0.5 * mean / std::max<double>(1, nbr[v].size());
    });
    W.swap(next);
  }
  return SparsifyWeights(W);
}

}  // namespace aura
