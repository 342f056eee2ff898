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

// Builds every body of `members` against `family` in parallel (oneTBB), reporting one progress
// line per finished member with its stage times. Fails on the first member that fails.
// `times`, if given, receives each member's stage times in member order. `bad_tets`, if given:
// on failure, the union (sorted, no repeats) of the template tets the failing members' aura
// fits could not keep (BuildCharacterModel), and the error is the first of a member that
// failed otherwise, if any (then *bad_tets is empty).
absl::StatusOr<std::vector<CharacterModel>> BuildFamilyMembers(
    const FamilyTemplate& family, std::vector<Body> members, const ProgressFn& progress = nullptr,
    std::vector<CharacterBuildTimes>* times = nullptr, std::vector<int>* bad_tets = nullptr);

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
