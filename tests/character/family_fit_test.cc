// Building a real-mesh family with the narrow-gap tets no member can keep removed
// (family_fit.h): the MakeHuman man and woman of ../shared, whose toes sit differently.
#include "core/character/family_fit.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "core/aura/aura_prune.h"
#include "core/aura/skin_face_tets.h"
#include "core/character/character_codec.h"
#include "core/character/character_summary.h"
#include "core/geometry/tetrahedron.h"
#include "core/io/family.h"

namespace aura {
namespace {

const std::string kCharacters = std::string(AURA_SHARED_DIR) + "/data/characters";

// The man as template (aura-build family's options for real meshes), the woman as member.
struct ManAndWoman {
  std::shared_ptr<const FamilyTemplate> family;
  std::vector<Body> members;
};

ManAndWoman Import() {
  ManAndWoman out;
  Result<FamilyImport> imported = ImportGltfFamily(
      {kCharacters + "/mh_male_average.glb", kCharacters + "/mh_female_average.glb"});
  EXPECT_TRUE(imported.ok()) << imported.error().ToString();
  if (!imported.ok()) return out;
  AuraOptions options;
  options.allow_all_skin_tets = true;
  options.min_tet_volume_m3 = 1e-14;
  options.min_dihedral_deg = 0.4;
  options.split_skin_chords = true;
  auto family = BuildFamilyTemplate("mh", std::move(imported->bodies[0]), options);
  EXPECT_TRUE(family.ok()) << family.status();
  if (family.ok()) out.family = *family;
  out.members.push_back(std::move(imported->bodies[1]));
  return out;
}

TEST(FamilyFit, TheMakeHumanWomanFitsOnceTheToeGapsArePruned) {
  if (!std::filesystem::exists(kCharacters + "/mh_female_average.glb")) {
    GTEST_SKIP() << "no shared characters at " << kCharacters;
  }
  ManAndWoman f = Import();
  ASSERT_TRUE(f.family);
  const AuraMesh& original = f.family->model.aura;
  // Without pruning the woman's fit fails.
  MemberAuraFit fit;
  const auto direct = BuildCharacterModel(*f.family, f.members[0], nullptr, &fit);
  ASSERT_FALSE(direct.ok());
  const std::vector<int>& bad = fit.bad_tets;
  ASSERT_FALSE(bad.empty());
  // Too small a budget: the fit's own error comes back.
  GapPruningOptions tight;
  tight.max_pruned_fraction = 0.0005;
  const auto refused = BuildFamilyPruningGaps(f.family, f.members, tight);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.status(), direct.status());

  GapPruningReport report;
  const auto built = BuildFamilyPruningGaps(f.family, f.members, {}, nullptr, &report);
  ASSERT_TRUE(built.ok()) << built.status();
  std::printf("  pruned %d of %d tets in %d rounds, within y [%.3f, %.3f] m\n", report.pruned_tets,
              original.NumTets(), report.rounds, report.region.min().y(), report.region.max().y());
  // One round: exactly the tets the woman's fit could not keep go, and her fit of the rest
  // stays as it was (fitting the pruned mesh again would fold other tets beside them).
  EXPECT_EQ(report.rounds, 1);
  EXPECT_EQ(report.pruned_tets, static_cast<int>(bad.size()));
  const AuraMesh& pruned = built->family->model.aura;
  EXPECT_EQ(pruned.pruned_tets, report.pruned_tets);
  EXPECT_EQ(pruned.NumTets(), original.NumTets() - report.pruned_tets);
  ASSERT_EQ(built->members.size(), 1u);
  const CharacterModel& woman = built->members[0];
  EXPECT_EQ(woman.aura.T, pruned.T);  // the members still correspond tet by tet
  EXPECT_EQ(woman.aura.pruned_tets, pruned.pruned_tets);
  std::vector<int> source_rows;
  EXPECT_EQ(WithoutTets(original, bad, &source_rows).T, pruned.T);
  ASSERT_EQ(static_cast<int>(source_rows.size()), woman.aura.NumVertices());
  for (int v = 0; v < woman.aura.NumVertices(); ++v) {
    ASSERT_EQ(woman.aura.V.row(v), fit.V.row(source_rows[v])) << "vertex " << v;
  }
  for (const CharacterModel* m : {&built->family->model, &woman}) {
    SCOPED_TRACE(m->body.name);
    EXPECT_EQ(ValidateAuraMesh(m->aura, m->body.skin, 1e-14), "");
    EXPECT_GT(MinSignedVolume(m->aura.V, m->aura.T), 1e-14);
  }
  // What pruning gives up: the skin triangles of those gaps bound no tet; chord splitting, the
  // global untangling and keeping the fits keep them few (MakeHuman: 17 of 26756), and all
  // of them are between the toes (the soles are at y = 0).
  const CharacterSummary summary = Summarize(woman);
  std::printf("  %d of %d skin triangles bound no tet\n", summary.skin_triangles_without_tet,
              summary.skin_triangles);
  EXPECT_GT(summary.skin_triangles_without_tet, 0);
  EXPECT_LT(summary.skin_triangles_without_tet, 0.001 * summary.skin_triangles);
  const std::vector<SkinFaceTet> face_tets = SkinFaceTets(woman.aura, woman.body.skin);
  int uncovered = 0;
  for (size_t f = 0; f < face_tets.size(); ++f) {
    if (face_tets[f].tet >= 0) continue;
    ++uncovered;
    for (const TriMesh* skin : {&built->family->model.body.skin, &woman.body.skin}) {
      for (int k = 0; k < 3; ++k) EXPECT_LT(skin->V(skin->F(f, k), 1), 0.03) << "triangle " << f;
    }
  }
  EXPECT_EQ(uncovered, summary.skin_triangles_without_tet);
  // The count survives the asset file.
  const auto decoded = FromAssetProto(ToAssetProto(woman));
  ASSERT_TRUE(decoded.ok()) << decoded.status();
  EXPECT_EQ(decoded->aura.pruned_tets, report.pruned_tets);
}

}  // namespace
}  // namespace aura
