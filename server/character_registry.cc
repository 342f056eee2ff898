#include "server/character_registry.h"

#include "absl/strings/str_cat.h"

namespace aura::server {

absl::StatusOr<std::shared_ptr<const CharacterRegistry>> CharacterRegistry::FromModels(
    std::vector<CharacterModelPtr> models) {
  Map map;
  for (CharacterModelPtr& m : models) {
    if (m == nullptr || m->body.name.empty()) {
      return absl::InvalidArgumentError("character with an empty name");
    }
    const std::string name = m->body.name;
    if (!map.emplace(name, std::move(m)).second) {
      return absl::InvalidArgumentError(absl::StrCat("two characters are named \"", name, "\""));
    }
  }
  return std::shared_ptr<const CharacterRegistry>(new CharacterRegistry(std::move(map)));
}

CharacterModelPtr CharacterRegistry::Find(std::string_view name) const {
  auto it = characters_.find(name);
  return it == characters_.end() ? nullptr : it->second;
}

}  // namespace aura::server
