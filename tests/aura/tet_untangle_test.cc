// The untangler (tet_untangle.h): its energy's derivative against finite differences, its value
// at the identity, and folds it must open while leaving pinned vertices where they are.
#include "core/aura/tet_untangle.h"

#include <gtest/gtest.h>

#include <random>

#include "core/geometry/tetrahedron.h"

namespace aura {
namespace {

TEST(TetDistortionEnergy, DerivativeMatchesFiniteDifferences) {
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0, 1);
  for (double eps : {1.0, 1e-2, 1e-4}) {
    for (int trial = 0; trial < 20; ++trial) {
      Eigen::Matrix3d F;
      for (int k = 0; k < 9; ++k) F(k) = n(rng);  // inverted about half the time
      Eigen::Matrix3d dF;
      TetDistortionEnergy(F, eps, 0.5, &dF);
      // Relative to the whole gradient: a fold at small eps has an energy of ~1/eps^2 whose
      // curvature limits the central difference's accuracy in the small entries.
      double worst = 0;
      for (int k = 0; k < 9; ++k) {
        const double h = 1e-7;
        Eigen::Matrix3d Fp = F, Fm = F;
        Fp(k) += h, Fm(k) -= h;
        const double fd =
            (TetDistortionEnergy(Fp, eps, 0.5) - TetDistortionEnergy(Fm, eps, 0.5)) / (2 * h);
        worst = std::max(worst, std::abs(fd - dF(k)) / std::max(1.0, dF.norm()));
      }
      EXPECT_LT(worst, 1e-5) << "eps " << eps << " F\n" << F;
    }
  }
}

TEST(TetDistortionEnergy, IdentityIsAStationaryMinimumAsEpsVanishes) {
  Eigen::Matrix3d dF;
  // tr(I) = 3, chi(1) -> 1: (1 - theta) 3 + theta 2.
  EXPECT_NEAR(TetDistortionEnergy(Eigen::Matrix3d::Identity(), 1e-9, 0.5, &dF), 2.5, 1e-12);
  EXPECT_LT(dF.norm(), 1e-9);
  // Any rotation costs the same; a stretch or a fold costs more.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
  EXPECT_NEAR(TetDistortionEnergy(R, 1e-9, 0.5), 2.5, 1e-9);
  EXPECT_GT(TetDistortionEnergy(Eigen::Vector3d(1.5, 1, 1).asDiagonal(), 1e-9, 0.5), 2.5);
  EXPECT_GT(TetDistortionEnergy(Eigen::Vector3d(-1, 1, 1).asDiagonal(), 1e-3, 0.5), 100);
}

// A regular grid of cubes, five tets each, boundary vertices pinned. Interior vertices are
// thrown about until tets fold; the untangler must open every one.
struct Grid {
  Vertices V;
  Tetrahedra T;
  std::vector<int> interior;
};

Grid CubeGrid(int n) {
  Grid g;
  const auto id = [n](int i, int j, int k) { return (k * (n + 1) + j) * (n + 1) + i; };
  g.V.resize((n + 1) * (n + 1) * (n + 1), 3);
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        g.V.row(id(i, j, k)) << i, j, k;
        if (i > 0 && j > 0 && k > 0 && i < n && j < n && k < n) g.interior.push_back(id(i, j, k));
      }
  std::vector<Eigen::Vector4i> tets;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        int c[8];
        for (int b = 0; b < 8; ++b) c[b] = id(i + (b & 1), j + (b >> 1 & 1), k + (b >> 2 & 1));
        // Alternate the five-tet split so that neighbouring cubes share face diagonals.
        const bool odd = (i + j + k) % 2;
        const int split[2][5][4] = {
            {{0, 1, 2, 4}, {1, 3, 2, 7}, {1, 4, 5, 7}, {2, 4, 7, 6}, {1, 2, 4, 7}},
            {{0, 1, 3, 5}, {0, 3, 2, 6}, {0, 5, 4, 6}, {3, 5, 6, 7}, {0, 3, 5, 6}}};
        for (const auto& s : split[odd]) {
          Eigen::Vector4i t(c[s[0]], c[s[1]], c[s[2]], c[s[3]]);
          if (SignedVolume(g.V.row(t[0]), g.V.row(t[1]), g.V.row(t[2]), g.V.row(t[3])) < 0)
            std::swap(t[2], t[3]);
          tets.push_back(t);
        }
      }
  g.T.resize(tets.size(), 4);
  for (size_t t = 0; t < tets.size(); ++t) g.T.row(t) = tets[t].transpose();
  return g;
}

double MinVolumeRatio(const Vertices& x, const Grid& g, const TetGradients& rest) {
  double m = 1e9;
  for (int t = 0; t < g.T.rows(); ++t)
    m = std::min(
        m, SignedVolume(x.row(g.T(t, 0)), x.row(g.T(t, 1)), x.row(g.T(t, 2)), x.row(g.T(t, 3))) /
               rest.volumes[t]);
  return m;
}

TEST(UntangleRegion, OpensFoldsAndLeavesPinnedVerticesAlone) {
  const Grid g = CubeGrid(4);
  const TetGradients rest = ComputeTetGradients(g.V, g.T).value();
  std::vector<std::vector<int>> vertex_tets(g.V.rows());
  for (int t = 0; t < g.T.rows(); ++t)
    for (int k = 0; k < 4; ++k) vertex_tets[g.T(t, k)].push_back(t);
  ASSERT_EQ(g.interior.size(), 27u);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.9, 0.9);
  Vertices x = g.V;
  for (int v : g.interior)
    for (int c = 0; c < 3; ++c) x(v, c) += u(rng);
  // The boundary shears too (pinned there), as a character's skin does.
  for (int v = 0; v < x.rows(); ++v) x(v, 0) += 0.3 * g.V(v, 2);
  const Vertices pinned = x;
  ASSERT_LT(MinVolumeRatio(x, g, rest), 0) << "the test needs folds to start from";

  const UntangleReport report = UntangleRegion(rest, g.T, vertex_tets, g.interior, {}, &x);
  EXPECT_TRUE(report.untangled);
  EXPECT_GT(report.rounds, 0);
  EXPECT_GT(report.iterations, 0);
  EXPECT_LT(report.min_volume_ratio_before, 0);
  EXPECT_GE(report.min_volume_ratio, UntangleOptions{}.min_volume_ratio);
  EXPECT_NEAR(MinVolumeRatio(x, g, rest), report.min_volume_ratio, 1e-12);
  std::vector<char> is_free(x.rows(), 0);
  for (int v : g.interior) is_free[v] = 1;
  for (int v = 0; v < x.rows(); ++v) {
    if (!is_free[v]) {
      EXPECT_EQ(x.row(v), pinned.row(v)) << v;
    }
  }
}

}  // namespace
}  // namespace aura
