// Building whole families of characters: every member of a family in parallel, the built-in
// cast from the parametric body model, and saving a family as one asset file per character.
// aura-build, aura-bench and aura-server all build through here.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "absl/status/statusor.h"
#include "core/character/character_builder.h"

namespace aura {

// What the pruning rounds of a family build (family_fit.h) give to BuildFamilyMembers and take
// from it, per member in member order.
struct MemberFits {
  std::vector<MemberAuraFit> kept;  // in: BuildCharacterModel's `kept_fit` (none if empty)
  std::vector<MemberAuraFit> fits;  // out: every member's aura fit, failed or not
  // out, on failure: the union (sorted, no repeats) of the template tets the failing members'
  // aura fits could not keep; empty if a member failed otherwise (the error is then that one).
  std::vector<int> bad_tets;
};

// Builds every body of `members` against `family` in parallel (oneTBB), reporting one progress
// line per finished member with its stage times. Fails on the first member that fails.
// `times`, if given, receives each member's stage times in member order.
absl::StatusOr<std::vector<CharacterModel>> BuildFamilyMembers(
    const FamilyTemplate& family, std::vector<Body> members, const ProgressFn& progress = nullptr,
    std::vector<CharacterBuildTimes>* times = nullptr, MemberFits* fits = nullptr);

struct BuiltFamily {
  std::shared_ptr<const FamilyTemplate> family;
  std::vector<CharacterModel> members;  // the template character is family->model
};

// The built-in cast: the parametric body model's template, its aura mesh, and every member of
// BuiltInCast(). Deterministic.
absl::StatusOr<BuiltFamily> BuildBuiltInCast(const AuraOptions& options = {},
                                             const ProgressFn& progress = nullptr);

// Saves the template character and every member as DIR/<name>.aura (DIR is created) and
// returns the summary: {family, template, template_build_seconds, aura_offset_m,
// characters: [CharacterSummary JSON, template first]}.
absl::StatusOr<nlohmann::json> SaveFamily(const BuiltFamily& built, const std::string& dir);

}  // namespace aura
