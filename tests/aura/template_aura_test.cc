#include "core/aura/template_aura.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "core/geometry/tetrahedron.h"
#include "tests/aura/test_shapes.h"

namespace aura {
namespace {

// Sphere skin of radius 0.25 m (2562 vertices): the offset surface is the sphere of radius
// 0.25 + d, a known answer for every outer vertex.
class SphereTemplate : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    skin_ = new TriMesh(testing::Icosphere(0.25, 4));
    const auto start = std::chrono::steady_clock::now();
    aura_ = new AuraMesh(BuildTemplateAura(*skin_, options_, {}, &report_).value());
    seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("sphere template: %d skin + %d outer + %d Steiner vertices, %d tets, min vol "
                "%.3g m^3, min dihedral %.2f deg, max radius-edge %.2f; grid %.2fs iso %.2fs "
                "remesh %.2fs tetgen %.2fs total %.2fs\n",
                aura_->num_skin_vertices, report_.outer_vertices, report_.steiner_points,
                aura_->NumTets(), report_.quality.min_signed_volume_m3,
                report_.quality.min_dihedral_deg, report_.quality.max_radius_edge_ratio,
                report_.seconds_grid, report_.seconds_iso, report_.seconds_remesh,
                report_.seconds_tetgen, seconds_);
  }
  static void TearDownTestSuite() {
    delete skin_;
    delete aura_;
  }
  static inline AuraOptions options_;
  static inline TriMesh* skin_ = nullptr;
  static inline AuraMesh* aura_ = nullptr;
  static inline AuraBuildReport report_;
  static inline double seconds_ = 0;
};

TEST_F(SphereTemplate, OuterBoundaryLiesAtTheOffsetDistance) {
  const double r = 0.25 + options_.offset_m;
  ASSERT_GT(aura_->outer_faces.rows(), 0);
  for (int f = 0; f < aura_->outer_faces.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(aura_->V.row(aura_->outer_faces(f, k)).norm(), r, 0.003);
  // rest_signed_distance: 0 on the skin, ~d on the outer surface, in [0, d] between.
  for (int v = 0; v < aura_->NumVertices(); ++v) {
    const double expected = v < aura_->num_skin_vertices ? 0.0 : aura_->V.row(v).norm() - 0.25;
    EXPECT_NEAR(aura_->rest_signed_distance[v], std::max(0.0, expected), 0.002) << v;
  }
}

TEST_F(SphereTemplate, InnerBoundaryIsExactlyTheSkinAndTetsArePositive) {
  EXPECT_EQ(ValidateAuraMesh(*aura_, *skin_, options_.min_tet_volume_m3), "");
  EXPECT_TRUE(aura_->V.topRows(skin_->V.rows()) == skin_->V);
  EXPECT_GT(MinSignedVolume(aura_->V, aura_->T), options_.min_tet_volume_m3);
  EXPECT_GT(report_.quality.min_dihedral_deg, options_.min_dihedral_deg);
  // Shell volume 4/3 pi (0.37^3 - 0.25^3) = 0.1467 m^3 (polyhedral: a little less).
  double vol = 0;
  for (int t = 0; t < aura_->NumTets(); ++t)
    vol += SignedVolume(aura_->V.row(aura_->T(t, 0)), aura_->V.row(aura_->T(t, 1)),
                        aura_->V.row(aura_->T(t, 2)), aura_->V.row(aura_->T(t, 3)));
  EXPECT_NEAR(vol, 4.0 / 3 * M_PI * (std::pow(0.37, 3) - std::pow(0.25, 3)), 0.004);
}

TEST_F(SphereTemplate, Size) {
  // A 2562-vertex skin: the inner boundary alone needs >= 5120 tets; the count must stay
  // a small multiple of that.
  EXPECT_GT(aura_->NumTets(), 5120);
  EXPECT_LT(aura_->NumTets(), 40000);
  std::printf("sphere template aura: %d tets in %.2f s\n", static_cast<int>(aura_->NumTets()), seconds_);
}

TEST(BuildTemplateAura, RejectsAnOpenSkinAndBadOptions) {
  TriMesh open = testing::Icosphere(0.2, 2);
  open.F.conservativeResize(open.F.rows() - 1, 3);
  EXPECT_TRUE(absl::IsInvalidArgument(BuildTemplateAura(open, AuraOptions{}).status()));
  AuraOptions bad;
  bad.grid_spacing_m = 0.1;
  EXPECT_TRUE(absl::IsInvalidArgument(BuildTemplateAura(testing::Icosphere(0.2, 2), bad).status()));
}

TEST(BuildTemplateAura, MissingTetgenIsAClearError) {
  AuraOptions opt;
  opt.tetgen_program = "/nonexistent/tetgen";
  const absl::StatusOr<AuraMesh> aura = BuildTemplateAura(testing::Icosphere(0.2, 2), opt);
  ASSERT_FALSE(aura.ok());
  EXPECT_TRUE(absl::IsNotFound(aura.status())) << aura.status();
  EXPECT_NE(aura.status().message().find("tetgen"), std::string::npos) << aura.status();
}

}  // namespace
}  // namespace aura
