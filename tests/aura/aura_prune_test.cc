// Removing tets from an aura (aura_prune.h) on a sphere shell: what goes, what stays, and how
// the pruned aura still validates and still fits.
#include "core/aura/aura_prune.h"

#include <gtest/gtest.h>

#include <set>

#include "core/aura/arap_fit.h"
#include "core/aura/skin_face_tets.h"
#include "core/geometry/tetrahedron.h"
#include "tests/aura/test_shapes.h"

namespace aura {
namespace {

class AuraPruneTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    skin_ = new TriMesh(testing::Icosphere(0.2, 3));
    shell_ = new AuraMesh(
        testing::ShellMesh(*skin_, testing::Icosphere(0.32, 2), Eigen::Vector3d::Zero()));
    shell_->rest_signed_distance.resize(shell_->NumVertices());
    for (int v = 0; v < shell_->NumVertices(); ++v) {
      shell_->rest_signed_distance[v] = std::max(0.0, shell_->V.row(v).norm() - 0.2);
    }
  }
  static void TearDownTestSuite() {
    delete shell_;
    delete skin_;
  }
  // The tets with a corner within radius_m of `center`.
  static std::vector<int> TetsNear(const Eigen::Vector3d& center, double radius_m) {
    std::vector<int> out;
    for (int t = 0; t < shell_->NumTets(); ++t) {
      for (int k = 0; k < 4; ++k) {
        if ((shell_->V.row(shell_->T(t, k)).transpose() - center).norm() < radius_m) {
          out.push_back(t);
          break;
        }
      }
    }
    return out;
  }
  static TriMesh* skin_;
  static AuraMesh* shell_;
};
TriMesh* AuraPruneTest::skin_ = nullptr;
AuraMesh* AuraPruneTest::shell_ = nullptr;

TEST_F(AuraPruneTest, NothingRemovedIsTheSameMesh) {
  const AuraMesh same = WithoutTets(*shell_, {});
  EXPECT_EQ(same.V, shell_->V);
  EXPECT_EQ(same.T, shell_->T);
  EXPECT_EQ(same.outer_faces, shell_->outer_faces);
  EXPECT_EQ(same.rest_signed_distance, shell_->rest_signed_distance);
  EXPECT_EQ(same.pruned_tets, 0);
  EXPECT_EQ(ValidateAuraMesh(same, *skin_, 0), "");
}

TEST_F(AuraPruneTest, RemovesTheTetsAndTheFreeVerticesOnlyTheyUsed) {
  // A pocket at the skin: the tets within 4 cm of a point on the sphere.
  const Eigen::Vector3d pole(0, 0.2, 0);
  std::vector<int> removed = TetsNear(pole, 0.04);
  ASSERT_GT(removed.size(), 10u);
  removed.push_back(removed.front());  // repeats are allowed
  std::vector<int> source_rows;
  const AuraMesh pruned = WithoutTets(*shell_, removed, &source_rows);
  const int count = static_cast<int>(removed.size()) - 1;
  EXPECT_EQ(pruned.NumTets(), shell_->NumTets() - count);
  EXPECT_EQ(pruned.pruned_tets, count);
  EXPECT_EQ(WithoutTets(pruned, {0}).pruned_tets, count + 1);  // it accumulates

  // The vertices that stay: every skin vertex, and the free ones a kept tet uses, in order.
  const std::set<int> gone(removed.begin(), removed.end());
  std::vector<char> used(shell_->NumVertices(), 0);
  for (int v = 0; v < shell_->num_skin_vertices; ++v) used[v] = 1;
  std::vector<Eigen::RowVector4i> kept;
  for (int t = 0; t < shell_->NumTets(); ++t) {
    if (gone.count(t)) continue;
    kept.push_back(shell_->T.row(t));
    for (int k = 0; k < 4; ++k) used[shell_->T(t, k)] = 1;
  }
  std::vector<int> old_of;
  for (int v = 0; v < shell_->NumVertices(); ++v) {
    if (used[v]) old_of.push_back(v);
  }
  ASSERT_EQ(pruned.NumVertices(), static_cast<int>(old_of.size()));
  EXPECT_EQ(source_rows, old_of);
  EXPECT_LT(pruned.NumVertices(), shell_->NumVertices());  // the pocket's interior points went
  EXPECT_EQ(pruned.num_skin_vertices, shell_->num_skin_vertices);
  for (int v = 0; v < pruned.NumVertices(); ++v) {
    ASSERT_EQ(pruned.V.row(v), shell_->V.row(old_of[v]));
    ASSERT_EQ(pruned.rest_signed_distance[v], shell_->rest_signed_distance[old_of[v]]);
  }
  // Every kept tet, in order, on the same points, still positive.
  ASSERT_EQ(pruned.NumTets(), static_cast<int>(kept.size()));
  for (int t = 0; t < pruned.NumTets(); ++t) {
    for (int k = 0; k < 4; ++k) ASSERT_EQ(old_of[pruned.T(t, k)], kept[t][k]);
  }
  EXPECT_EQ(pruned.outer_faces.rows(), shell_->outer_faces.rows());  // the pocket is at the skin
  EXPECT_EQ(ValidateAuraMesh(pruned, *skin_, 0), "");
  // The unpruned contract no longer holds, and the validator says so without the count.
  AuraMesh unmarked = pruned;
  unmarked.pruned_tets = 0;
  EXPECT_NE(ValidateAuraMesh(unmarked, *skin_, 0), "");
}

TEST_F(AuraPruneTest, SkinFacesOfThePocketBoundNoTet) {
  const Eigen::Vector3d pole(0, 0.2, 0);
  const std::vector<int> removed = TetsNear(pole, 0.04);
  const std::set<int> gone(removed.begin(), removed.end());
  const std::vector<SkinFaceTet> before = SkinFaceTets(*shell_, *skin_);
  const AuraMesh pruned = WithoutTets(*shell_, removed);
  const std::vector<SkinFaceTet> after = SkinFaceTets(pruned, *skin_);
  int without = 0;
  for (int f = 0; f < skin_->F.rows(); ++f) {
    const bool pocket = gone.count(before[f].tet) > 0;
    EXPECT_EQ(after[f].tet < 0, pocket) << "face " << f;
    without += pocket;
    if (pocket) {
      EXPECT_LT(
          AuraPointOnSkinFace(pruned, after[f], Eigen::Vector3d::Constant(1.0 / 3), 0.002).tet, 0);
    }
  }
  EXPECT_GT(without, 0);
}

TEST_F(AuraPruneTest, AFoldedSkinFaceTetKeepsItsFaceAndGivesUpTheTetsAroundItsApex) {
  const int ns = shell_->num_skin_vertices;
  const std::vector<SkinFaceTet> faces = SkinFaceTets(*shell_, *skin_);
  std::vector<char> on_face(shell_->NumTets(), 0);
  for (const SkinFaceTet& f : faces) on_face[f.tet] = 1;
  // A skin-face tet with a free apex that also has tets holding no skin face.
  int face = -1;
  std::vector<int> around;
  for (size_t f = 0; f < faces.size() && face < 0; ++f) {
    const int v = shell_->T(faces[f].tet, faces[f].apex);
    if (v < ns) continue;
    around.clear();
    for (int t = 0; t < shell_->NumTets(); ++t) {
      const auto row = shell_->T.row(t);
      if (!on_face[t] && (row.array() == v).any()) around.push_back(t);
    }
    if (!around.empty()) face = static_cast<int>(f);
  }
  ASSERT_GE(face, 0);
  const int folded = faces[face].tet;
  int on_skin_faces = -1;
  EXPECT_EQ(TetsToPruneFor(*shell_, *skin_, {folded}, &on_skin_faces), around);
  EXPECT_EQ(on_skin_faces, 1);

  // Once they are gone the face still bounds its tet, and the apex is held by skin-face tets
  // only: the next time that tet folds, it goes itself.
  const AuraMesh pruned = WithoutTets(*shell_, around);
  const std::vector<SkinFaceTet> after = SkinFaceTets(pruned, *skin_);
  ASSERT_GE(after[face].tet, 0);
  EXPECT_EQ(TetsToPruneFor(pruned, *skin_, {after[face].tet}, &on_skin_faces),
            std::vector<int>{after[face].tet});
  EXPECT_EQ(on_skin_faces, 1);

  // A folded tet that holds no skin face goes, alone; repeats count once.
  const int inner = around.front();
  EXPECT_EQ(TetsToPruneFor(*shell_, *skin_, {inner, inner}, &on_skin_faces),
            std::vector<int>{inner});
  EXPECT_EQ(on_skin_faces, 0);
}

TEST_F(AuraPruneTest, APrunedShellStillFitsAScaledSkin) {
  const AuraMesh pruned = WithoutTets(*shell_, TetsNear(Eigen::Vector3d(0.2, 0, 0), 0.05));
  const ArapFitter fitter = ArapFitter::Create(pruned).value();
  Vertices out;
  ArapReport report;
  ASSERT_TRUE(fitter.Fit(1.2 * pruned.V.topRows(pruned.num_skin_vertices), {}, &out, &report).ok());
  EXPECT_TRUE(report.bad_tets.empty());
  EXPECT_GT(MinSignedVolume(out, pruned.T), 0);
}

}  // namespace
}  // namespace aura
