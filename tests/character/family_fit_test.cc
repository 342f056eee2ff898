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
  absl::StatusOr<FamilyImport> imported = ImportGltfFamily(
      {kCharacters + "/mh_male_average.glb", kCharacters + "/mh_female_average.glb"});
  EXPECT_TRUE(imported.ok()) << imported.status();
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
  // One round: the tets the woman's fit folded that hold no skin face go, and so do the tets
  // holding no skin face around the free apex of each folded skin-face tet; her fit of the rest
  // is kept and untangled where it still folds (fitting the pruned mesh again would fold other
  // tets beside the removed ones).
  EXPECT_EQ(report.rounds, 1);
  const std::vector<int> removed = TetsToPruneFor(original, f.family->model.body.skin, bad);
  EXPECT_EQ(report.pruned_tets, static_cast<int>(removed.size()));
  EXPECT_LE(report.pruned_tets, 0.03 * original.NumTets());
  const AuraMesh& pruned = built->family->model.aura;
  EXPECT_EQ(pruned.pruned_tets, report.pruned_tets);
  EXPECT_EQ(pruned.NumTets(), original.NumTets() - report.pruned_tets);
  ASSERT_EQ(built->members.size(), 1u);
  const CharacterModel& woman = built->members[0];
  EXPECT_EQ(woman.aura.T, pruned.T);  // the members still correspond tet by tet
  EXPECT_EQ(woman.aura.pruned_tets, pruned.pruned_tets);
  std::vector<int> source_rows;
  EXPECT_EQ(WithoutTets(original, removed, &source_rows).T, pruned.T);
  ASSERT_EQ(static_cast<int>(source_rows.size()), woman.aura.NumVertices());
  int moved = 0;
  for (int v = 0; v < woman.aura.NumVertices(); ++v) {
    if (woman.aura.V.row(v) == fit.V.row(source_rows[v])) continue;
    ++moved;  // only the untangling near the toes moves a vertex (the soles are at y = 0)
    EXPECT_GE(v, pruned.num_skin_vertices);
    EXPECT_LT(pruned.V(v, 1), 0.05) << "vertex " << v;
  }
  std::printf("  %d of the woman's aura vertices untangled after pruning\n", moved);
  for (const CharacterModel* m : {&built->family->model, &woman}) {
    SCOPED_TRACE(m->body.name);
    EXPECT_EQ(ValidateAuraMesh(m->aura, m->body.skin, 1e-14), "");
    EXPECT_GT(MinSignedVolume(m->aura.V, m->aura.T), 1e-14);
    // No skin triangle is given up: each still bounds its tet, and so the inner boundary is
    // still the whole skin; only tets off the skin in the toe gaps went.
    const std::vector<SkinFaceTet> face_tets = SkinFaceTets(m->aura, m->body.skin);
    int without = 0;
    for (const SkinFaceTet& face : face_tets) without += face.tet < 0;
    EXPECT_EQ(without, 0);
    EXPECT_EQ(Summarize(*m).skin_triangles_without_tet, 0);
  }
  // The count survives the asset file.
  const auto decoded = FromAssetProto(ToAssetProto(woman));
  ASSERT_TRUE(decoded.ok()) << decoded.status();
  EXPECT_EQ(decoded->aura.pruned_tets, report.pruned_tets);
}

}  // namespace
}  // namespace aura
