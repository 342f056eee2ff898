#include "core/aura/tetgen_runner.h"

#include <gtest/gtest.h>

#include "tests/aura/test_shapes.h"

namespace aura {
namespace {

TEST(FindTetgen, FindsTheProgramOnPathAndRejectsUnknownNames) {
  EXPECT_NE(FindTetgen(), "");
  EXPECT_EQ(FindTetgen("no_such_tetgen_program_xyz"), "");
  EXPECT_EQ(FindTetgen("/nonexistent/tetgen"), "");
}

TEST(RunTetgen, MissingProgramGivesAnActionableError) {
  TetgenInput in;
  const absl::StatusOr<TetgenOutput> out = RunTetgen(in, "-pQ", "no_such_tetgen_program_xyz");
  ASSERT_FALSE(out.ok());
  EXPECT_TRUE(absl::IsNotFound(out.status())) << out.status();
  EXPECT_NE(out.status().message().find("not on PATH"), std::string::npos) << out.status();
}

TEST(RunTetgen, FailingRunReportsTetgensLog) {
  // A single open triangle is not a closed PLC region with a hole inside; an unknown switch
  // makes TetGen itself exit with an error.
  TetgenInput in;
  in.points = Vertices::Identity(3, 3);
  in.facets.resize(1, 3);
  in.facets << 0, 1, 2;
  in.facet_markers = {1};
  const absl::StatusOr<TetgenOutput> out = RunTetgen(in, "-pQ -k!nonsense");
  ASSERT_FALSE(out.ok());
  EXPECT_TRUE(absl::IsInternal(out.status())) << out.status();
}

TEST(RunTetgen, ShellBetweenTwoSpheresKeepsBothSurfaces) {
  const TriMesh inner = testing::Icosphere(0.2, 2), outer = testing::Icosphere(0.32, 2);
  const AuraMesh shell = testing::ShellMesh(inner, outer, Eigen::Vector3d::Zero());
  ASSERT_GT(shell.T.rows(), 0);
  // Input points first and bit-identical.
  EXPECT_TRUE(shell.V.topRows(inner.V.rows()) == inner.V);
  EXPECT_TRUE(shell.V.middleRows(inner.V.rows(), outer.V.rows()) == outer.V);
  // Nothing is meshed inside the hole: every vertex lies in the shell.
  for (int v = 0; v < shell.V.rows(); ++v) {
    const double r = shell.V.row(v).norm();
    EXPECT_GE(r, 0.2 - 1e-9);
    EXPECT_LE(r, 0.32 + 1e-9);
  }
  // The volume equals the shell's polyhedral volume (sum of positive tets).
  double vol = 0;
  for (int t = 0; t < shell.T.rows(); ++t) {
    const Eigen::RowVector3d a = shell.V.row(shell.T(t, 0));
    const double v6 = (shell.V.row(shell.T(t, 1)) - a)
                          .dot((shell.V.row(shell.T(t, 2)) - a).cross(shell.V.row(shell.T(t, 3)) - a));
    ASSERT_GT(v6, 0);
    vol += v6 / 6;
  }
  EXPECT_NEAR(vol, 4.0 / 3 * M_PI * (0.32 * 0.32 * 0.32 - 0.2 * 0.2 * 0.2), 0.01);
}

}  // namespace
}  // namespace aura
