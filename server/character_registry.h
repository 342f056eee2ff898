// The characters a server serves: loaded once at start, immutable afterwards, shared
// read-only by every stream (shared_ptr<const CharacterModel>: one immutable model per character, a workspace per stream).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "core/character/character_model.h"

namespace aura::server {

class CharacterRegistry {
 public:
  using Map = std::map<std::string, CharacterModelPtr, std::less<>>;

  // Loads every *.aura file in `dir` in parallel (oneTBB), logging progress. If `dir` is
  // missing or holds no asset and `build_if_empty` is set, first builds the built-in cast
  // into it (builtin_cast.h; minutes, with progress in the log). Any unreadable asset fails
  // the whole load: a server must not start with half its cast. Defined in
  // character_registry_loading.cc, apart from the lookups, so that code needing only those
  // (the fuzzer) links neither the asset codec nor the cast builder.
  static absl::StatusOr<std::shared_ptr<const CharacterRegistry>> LoadDirectory(
      const std::string& dir, bool build_if_empty = true);

  // A registry of given models, keyed by body.name (tests, tools). Duplicate or empty names
  // are INVALID_ARGUMENT.
  static absl::StatusOr<std::shared_ptr<const CharacterRegistry>> FromModels(
      std::vector<CharacterModelPtr> models);

  // The character called `name`, or null.
  CharacterModelPtr Find(std::string_view name) const;
  const Map& characters() const { return characters_; }  // sorted by name
  size_t size() const { return characters_.size(); }

 private:
  explicit CharacterRegistry(Map characters) : characters_(std::move(characters)) {}
  Map characters_;
};

}  // namespace aura::server
