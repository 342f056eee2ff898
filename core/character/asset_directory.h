// An asset directory: every character of one or more families, one `<name>.aura` file each,
// as aura-build writes them. Loaded once, read-only afterwards.
#pragma once

#include <map>
#include <string>

#include "absl/status/statusor.h"
#include "core/character/character_model.h"

namespace aura {

struct AssetDirectory {
  std::string path;
  std::map<std::string, CharacterModelPtr> characters;  // by name

  // The character called `name`, or NOT_FOUND listing the names there are.
  absl::StatusOr<CharacterModelPtr> Find(const std::string& name) const;
  // The template character of `family` (the one its members were fitted to), if present.
  absl::StatusOr<CharacterModelPtr> FamilyTemplateOf(const std::string& family) const;
};

// Loads every *.aura file of `dir` in parallel. Fails if the directory is missing or empty,
// or any file is corrupt (naming it), or two files hold the same character name.
absl::StatusOr<AssetDirectory> LoadAssetDirectory(const std::string& dir);

}  // namespace aura
