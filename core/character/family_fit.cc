#include "core/character/family_fit.h"

#include <algorithm>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "core/aura/aura_prune.h"

namespace aura {

absl::StatusOr<BuiltFamily> BuildFamilyPruningGaps(std::shared_ptr<const FamilyTemplate> family,
                                                   std::vector<Body> members,
                                                   const GapPruningOptions& options,
                                                   const ProgressFn& progress,
                                                   GapPruningReport* report_out) {
  GapPruningReport report;
  report.region.setEmpty();
  const int original_tets = family->model.aura.NumTets() + family->model.aura.pruned_tets;
  MemberFits fits;
  for (int round = 0;; ++round) {
    absl::StatusOr<std::vector<CharacterModel>> models =
        BuildFamilyMembers(*family, members, progress, nullptr, &fits);
    const std::vector<int>& bad = fits.bad_tets;
    if (models.ok()) {
      if (report_out) *report_out = report;
      return BuiltFamily{std::move(family), *std::move(models)};
    }
    const absl::Status error = models.status();
    if (bad.empty()) return error;  // not a fit that left bad tets
    // Only narrow gaps may go, only so much, only so often: otherwise the members are too far
    // from the template, and the fit's error says where.
    const AuraMesh& aura = family->model.aura;
    const auto refuse = [&](const std::string& why) {
      if (progress) progress("not pruning: " + why);
      return error;
    };
    double farthest_m = 0;
    int far_tets = 0;
    for (int t : bad) {
      double nearest_m = aura.rest_signed_distance[aura.T(t, 0)];
      for (int k = 1; k < 4; ++k) {
        nearest_m = std::min(nearest_m, aura.rest_signed_distance[aura.T(t, k)]);
      }
      farthest_m = std::max(farthest_m, nearest_m);
      far_tets += nearest_m > options.max_skin_distance_m;
    }
    if (far_tets > 0) {
      return refuse(absl::StrFormat(
          "%d of the %d bad tets have no vertex within %.1f mm of the skin (one is %.1f mm away)",
          far_tets, bad.size(), 1e3 * options.max_skin_distance_m, 1e3 * farthest_m));
    }
    int on_skin_faces = 0;
    const std::vector<int> prune =
        TetsToPruneFor(aura, family->model.body.skin, bad, &on_skin_faces);
    if (round == options.max_rounds) {
      return refuse(absl::StrCat("still bad tets after ", round, " rounds"));
    }
    if (report.pruned_tets + static_cast<int>(prune.size()) >
        options.max_pruned_fraction * original_tets) {
      return refuse(absl::StrFormat("%d tets to remove, over %.1f%% of the template's",
                                    report.pruned_tets + static_cast<int>(prune.size()),
                                    100 * options.max_pruned_fraction));
    }
    for (int t : prune) {
      for (int k = 0; k < 4; ++k) report.region.extend(aura.V.row(aura.T(t, k)).transpose());
    }
    report.pruned_tets += static_cast<int>(prune.size());
    report.rounds = round + 1;
    if (progress) {
      progress(absl::StrFormat(
          "pruning round %d: %d tets in narrow skin gaps fold in a member's fit (%d on a skin "
          "face); removing %d, most holding no skin face (%d in all, %.2f%% of the template's), "
          "within x [%.3f, %.3f] y [%.3f, %.3f] z [%.3f, %.3f] m; keeping every member's fit of "
          "the rest",
          round + 1, bad.size(), on_skin_faces, prune.size(), report.pruned_tets,
          100.0 * report.pruned_tets / original_tets, report.region.min().x(),
          report.region.max().x(), report.region.min().y(), report.region.max().y(),
          report.region.min().z(), report.region.max().z()));
    }
    std::vector<int> source_rows;
    absl::StatusOr<std::shared_ptr<const FamilyTemplate>> pruned =
        WithoutTemplateTets(*family, prune, &source_rows);
    if (!pruned.ok()) return pruned.status();
    family = *std::move(pruned);
    // Every member's fit stays, in the pruned aura's rows: as it is where it holds, untangled
    // from there where a kept skin-face tet still folds. (Fitting again would fold other tets
    // next to the removed ones.)
    fits.kept.assign(members.size(), MemberAuraFit{});
    for (size_t i = 0; i < members.size(); ++i) {
      const MemberAuraFit& fitted = fits.fits[i];
      MemberAuraFit& kept = fits.kept[i];
      kept.seconds = fitted.seconds;
      kept.V.resize(static_cast<Eigen::Index>(source_rows.size()), 3);
      for (size_t r = 0; r < source_rows.size(); ++r) kept.V.row(r) = fitted.V.row(source_rows[r]);
    }
  }
}

}  // namespace aura
