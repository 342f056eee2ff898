// A member's aura fit carried across a pruning round (character_builder.h): kept as it is when
// it still holds every tet of the pruned template above the bound, untangled from where it is
// otherwise. On the built-in template and average woman (the suite's built cast).
#include <gtest/gtest.h>

#include "core/aura/aura_prune.h"
#include "core/character/character_builder.h"
#include "core/character/character_codec.h"
#include "core/geometry/tetrahedron.h"

namespace aura {
namespace {

struct TemplateAndWoman {
  std::shared_ptr<const FamilyTemplate> family;
  Body woman;
};

const TemplateAndWoman& Shared() {
  static const TemplateAndWoman shared = [] {
    TemplateAndWoman out;
    const std::string dir = AURA_TEST_CAST_DIR;
    auto tmpl = LoadCharacterModel(dir + "/template_average_man.aura");
    auto woman = LoadCharacterModel(dir + "/average_woman.aura");
    EXPECT_TRUE(tmpl.ok()) << tmpl.status();
    EXPECT_TRUE(woman.ok()) << woman.status();
    if (!tmpl.ok() || !woman.ok()) return out;
    auto family = FamilyTemplateFromModel(**tmpl);
    EXPECT_TRUE(family.ok()) << family.status();
    if (family.ok()) out.family = *std::move(family);
    out.woman = (*woman)->body;
    return out;
  }();
  return shared;
}

// A pocket of tets at the skin: those with a vertex within radius_m of skin vertex `v`.
std::vector<int> PocketAt(const AuraMesh& aura, int v, double radius_m) {
  std::vector<int> tets;
  for (int t = 0; t < aura.NumTets(); ++t) {
    for (int k = 0; k < 4; ++k) {
      if ((aura.V.row(aura.T(t, k)) - aura.V.row(v)).norm() < radius_m) {
        tets.push_back(t);
        break;
      }
    }
  }
  return tets;
}

Vertices Rows(const Vertices& V, const std::vector<int>& rows) {
  Vertices out(static_cast<Eigen::Index>(rows.size()), 3);
  for (size_t r = 0; r < rows.size(); ++r) out.row(r) = V.row(rows[r]);
  return out;
}

TEST(MemberFit, AFitStillValidOnThePrunedTemplateIsKeptAsItIs) {
  const TemplateAndWoman& s = Shared();
  ASSERT_TRUE(s.family);
  MemberAuraFit fit;
  const auto whole = BuildCharacterModel(*s.family, s.woman, nullptr, &fit);
  ASSERT_TRUE(whole.ok()) << whole.status();
  EXPECT_EQ(fit.V, whole->aura.V);
  EXPECT_TRUE(fit.bad_tets.empty());

  const std::vector<int> pocket = PocketAt(s.family->model.aura, 0, 0.03);
  ASSERT_GT(pocket.size(), 10u);
  std::vector<int> rows;
  const auto pruned = WithoutTemplateTets(*s.family, pocket, &rows);
  ASSERT_TRUE(pruned.ok()) << pruned.status();
  ASSERT_EQ(static_cast<int>(rows.size()), (*pruned)->model.aura.NumVertices());
  MemberAuraFit kept;
  kept.V = Rows(fit.V, rows);
  kept.seconds = fit.seconds;
  EXPECT_GT(kept.seconds, 0);

  MemberAuraFit again;
  const auto member = BuildCharacterModel(**pruned, s.woman, nullptr, &again, &kept);
  ASSERT_TRUE(member.ok()) << member.status();
  EXPECT_EQ(member->aura.V, kept.V);  // bit for bit: no new fit ran
  EXPECT_EQ(member->aura.T, (*pruned)->model.aura.T);
  EXPECT_EQ(member->aura.pruned_tets, static_cast<int>(pocket.size()));
  EXPECT_EQ(again.V, kept.V);
  EXPECT_GE(again.seconds, kept.seconds);  // the kept fit's time still counts
  EXPECT_GE(member->build_seconds, kept.seconds);
  // A fresh fit of the pruned template is a different (also valid) solution.
  const auto fresh = BuildCharacterModel(**pruned, s.woman);
  ASSERT_TRUE(fresh.ok()) << fresh.status();
  EXPECT_NE(fresh->aura.V, kept.V);
}

TEST(MemberFit, AFitThatFoldsIsUntangledFromWhereItIs) {
  const TemplateAndWoman& s = Shared();
  ASSERT_TRUE(s.family);
  const auto whole = BuildCharacterModel(*s.family, s.woman);
  ASSERT_TRUE(whole.ok()) << whole.status();
  const AuraMesh& aura = s.family->model.aura;
  // Fold one free vertex a few millimetres off the skin through it (mirrored through its
  // nearest skin vertex): its tets turn inside out.
  const int ns = aura.num_skin_vertices;
  int v = ns;
  while (!(aura.rest_signed_distance[v] > 0.003 && aura.rest_signed_distance[v] < 0.01)) ++v;
  MemberAuraFit folded;
  folded.V = whole->aura.V;
  Eigen::Index nearest = 0;
  (folded.V.topRows(ns).rowwise() - folded.V.row(v)).rowwise().squaredNorm().minCoeff(&nearest);
  folded.V.row(v) = 2 * folded.V.row(nearest) - folded.V.row(v);
  ASSERT_LE(MinSignedVolume(folded.V, aura.T), 0);
  MemberAuraFit repaired;
  const auto member = BuildCharacterModel(*s.family, s.woman, nullptr, &repaired, &folded);
  ASSERT_TRUE(member.ok()) << member.status();
  EXPECT_GT(MinSignedVolume(member->aura.V, member->aura.T), s.family->min_tet_volume_m3);
  EXPECT_EQ(repaired.V, member->aura.V);
  // No new fit: away from the fold every vertex is where the kept fit had it.
  int moved = 0;
  for (int u = 0; u < aura.NumVertices(); ++u) {
    if (member->aura.V.row(u) == folded.V.row(u)) continue;
    ++moved;
    EXPECT_GE(u, ns);
    EXPECT_LT((whole->aura.V.row(u) - whole->aura.V.row(v)).norm(), 0.05) << "vertex " << u;
  }
  EXPECT_GT(moved, 0);
}

TEST(MemberFit, AFitOfTheWrongShapeIsRefused) {
  const TemplateAndWoman& s = Shared();
  ASSERT_TRUE(s.family);
  MemberAuraFit short_by_one;
  short_by_one.V = s.family->model.aura.V.topRows(s.family->model.aura.NumVertices() - 1);
  const auto refused = BuildCharacterModel(*s.family, s.woman, nullptr, nullptr, &short_by_one);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(refused.status().message().find("rows"), std::string::npos) << refused.status();
  // The template's own rest positions are not this body's skin.
  MemberAuraFit others_skin;
  others_skin.V = s.family->model.aura.V;
  const auto foreign = BuildCharacterModel(*s.family, s.woman, nullptr, nullptr, &others_skin);
  ASSERT_FALSE(foreign.ok());
  EXPECT_EQ(foreign.status().code(), absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace aura
