#include "core/aura/arap_fit.h"

#include <gtest/gtest.h>

#include <chrono>

#include "core/geometry/tetrahedron.h"
#include "tests/aura/test_shapes.h"

namespace aura {
namespace {

double MinSignedVolume(const Vertices& V, const Tetrahedra& T) {
  double m = 1e300;
  for (int t = 0; t < T.rows(); ++t) {
    const Eigen::RowVector3d a = V.row(T(t, 0));
    m = std::min(m, (V.row(T(t, 1)) - a).dot((V.row(T(t, 2)) - a).cross(V.row(T(t, 3)) - a)) / 6);
  }
  return m;
}

class ArapFitTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    shell_ = new AuraMesh(testing::ShellMesh(testing::Icosphere(0.2, 3),
                                             testing::Icosphere(0.32, 2), Eigen::Vector3d::Zero()));
  }
  static void TearDownTestSuite() { delete shell_; }
  static AuraMesh* shell_;
};
AuraMesh* ArapFitTest::shell_ = nullptr;

TEST_F(ArapFitTest, UnchangedSkinLeavesTheAuraUnchanged) {
  const ArapFitter fitter = ArapFitter::Create(*shell_).value();
  Vertices out;
  ASSERT_TRUE(fitter.Fit(shell_->V.topRows(shell_->num_skin_vertices), {}, &out).ok());
  EXPECT_LT((out - shell_->V).cwiseAbs().maxCoeff(), 1e-9);
}

TEST_F(ArapFitTest, RigidlyMovedSkinMovesTheWholeAuraRigidly) {
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, -0.5).normalized()).toRotationMatrix();
  const Eigen::RowVector3d t(0.3, -1.2, 2.0);
  const Vertices rigid = (shell_->V * R.transpose()).rowwise() + t;
  ArapOptions opt;
  opt.tolerance_m = 1e-7;
  opt.max_iterations = 300;
  Vertices out;
  ArapReport rep;
  ASSERT_TRUE(ArapFitter::Create(*shell_)
                  ->Fit(rigid.topRows(shell_->num_skin_vertices), opt, &out, &rep)
                  .ok());
  EXPECT_TRUE(out.topRows(shell_->num_skin_vertices) == rigid.topRows(shell_->num_skin_vertices));
  // Known answer: the rigid motion itself has zero ARAP energy.
  EXPECT_LT((out - rigid).rowwise().norm().maxCoeff(), 1e-4) << rep.iterations << " iterations";
}

TEST_F(ArapFitTest, ScaledAndStretchedSkinsGiveNoInvertedTets) {
  const ArapFitter fitter = ArapFitter::Create(*shell_).value();
  const int ns = shell_->num_skin_vertices;
  for (const Eigen::Vector3d& scale : {Eigen::Vector3d(1.3, 1.3, 1.3), Eigen::Vector3d(0.75, 0.75, 0.75),
                                       Eigen::Vector3d(1.4, 0.8, 1.0)}) {
    const Vertices skin = shell_->V.topRows(ns) * scale.asDiagonal();
    Vertices out;
    ArapReport rep;
    ASSERT_TRUE(fitter.Fit(skin, {}, &out, &rep).ok()) << scale.transpose();
    EXPECT_GT(rep.min_signed_volume_m3, 1e-10);
    EXPECT_GT(MinSignedVolume(out, shell_->T), 1e-10);
    EXPECT_TRUE(out.topRows(ns) == skin);
    // The outer surface follows the skin and the shell keeps roughly its 0.12 m thickness
    // (ARAP resists the scale; tangential stretch thins it a little, compression thickens).
    if (scale.x() == scale.y()) {
      for (int v = ns; v < ns + 50; ++v) {
        const double thickness = out.row(v).norm() - 0.2 * scale.x();
        EXPECT_GT(thickness, 0.08) << scale.x();
        EXPECT_LT(thickness, 0.16) << scale.x();
      }
    }
  }
}

TEST_F(ArapFitTest, WrongSkinSizeIsAnError) {
  Vertices out;
  const absl::Status wrong = ArapFitter::Create(*shell_)->Fit(Vertices::Zero(3, 3), {}, &out);
  EXPECT_TRUE(absl::IsInvalidArgument(wrong)) << wrong;
  EXPECT_EQ(FitAuraToSkin(*shell_, Vertices::Zero(3, 3)).status(), wrong);
  AuraMesh no_free = *shell_;
  no_free.num_skin_vertices = static_cast<int>(no_free.V.rows());
  EXPECT_TRUE(absl::IsInvalidArgument(ArapFitter::Create(no_free).status()));
}

TEST_F(ArapFitTest, CollapsedSkinIsReportedNotReturned) {
  // Squashing the skin to a plane cannot give positive volumes next to it.
  const int ns = shell_->num_skin_vertices;
  const Vertices flat = shell_->V.topRows(ns) * Eigen::Vector3d(1, 1, 0).asDiagonal();
  ArapOptions opt;
  opt.max_repair_rounds = 1;
  opt.max_iterations = 10;
  Vertices out;
  ArapReport report;
  const absl::Status err = ArapFitter::Create(*shell_)->Fit(flat, opt, &out, &report);
  EXPECT_TRUE(absl::IsFailedPrecondition(err)) << err;
  EXPECT_NE(err.message().find("volume bound"), std::string::npos) << err;
  // Folds everywhere: too large a region for the global untangling, which is skipped.
  EXPECT_EQ(report.globally_untangled_vertices, 0);
  // The report names exactly the tets the fit could not keep: at or below the bound.
  std::vector<char> listed(shell_->NumTets(), 0);
  for (int t : report.bad_tets) listed[t] = 1;
  ASSERT_FALSE(report.bad_tets.empty());
  for (int t = 0; t < shell_->NumTets(); ++t) {
    const auto volume = [&](const Vertices& V) {
      return SignedVolume(V.row(shell_->T(t, 0)), V.row(shell_->T(t, 1)), V.row(shell_->T(t, 2)),
                          V.row(shell_->T(t, 3)));
    };
    ASSERT_EQ(listed[t] != 0, volume(out) <= opt.min_tet_volume_m3) << "tet " << t;
  }
}

TEST_F(ArapFitTest, RepairOpensAFoldWithoutRefittingTheRest) {
  const ArapFitter fitter = ArapFitter::Create(*shell_).value();
  const int ns = shell_->num_skin_vertices;
  Vertices fitted;
  ASSERT_TRUE(fitter.Fit(1.1 * shell_->V.topRows(ns), {}, &fitted).ok());
  // A valid fit comes back as it is.
  Vertices same = fitted;
  ArapReport report;
  ASSERT_TRUE(fitter.Repair({}, &same, &report).ok());
  EXPECT_EQ(same, fitted);
  EXPECT_EQ(report.iterations, 0);
  // One free vertex pushed through the skin folds its tets; Repair opens them by moving free
  // vertices near it only, and never a skin vertex.
  Vertices folded = fitted;
  const int v = ns + 5;
  folded.row(v) *= 0.2 / folded.row(v).norm() * 0.9;  // inside the skin sphere
  ASSERT_LE(MinSignedVolume(folded, shell_->T), 0);
  Vertices repaired = folded;
  ASSERT_TRUE(fitter.Repair({}, &repaired, &report).ok());
  EXPECT_EQ(report.iterations, 0);  // no ARAP iteration ran
  EXPECT_GT(MinSignedVolume(repaired, shell_->T), ArapOptions{}.min_tet_volume_m3);
  EXPECT_TRUE(repaired.topRows(ns) == folded.topRows(ns));
  int moved = 0;
  for (int u = ns; u < repaired.rows(); ++u) {
    if (repaired.row(u) == folded.row(u)) continue;
    ++moved;
    EXPECT_LT((folded.row(u) - folded.row(v)).norm(), 0.15) << "vertex " << u;
  }
  EXPECT_GT(moved, 0);
  EXPECT_LT(moved, (repaired.rows() - ns) / 4);
  // Wrong shape: an error, not a crash.
  Vertices short_by_one = fitted.topRows(fitted.rows() - 1);
  EXPECT_FALSE(fitter.Repair({}, &short_by_one).ok());
}

}  // namespace
}  // namespace aura
