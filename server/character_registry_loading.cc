// CharacterRegistry::LoadDirectory (character_registry.h): filling the registry from an asset
// directory.
#include <chrono>

#include <spdlog/spdlog.h>

#include "absl/strings/str_cat.h"
#include "core/asset/asset_file.h"
#include "core/character/asset_directory.h"
#include "server/builtin_cast.h"
#include "server/character_registry.h"

namespace aura::server {

absl::StatusOr<std::shared_ptr<const CharacterRegistry>> CharacterRegistry::LoadDirectory(
    const std::string& dir, bool build_if_empty) {
  const auto start = std::chrono::steady_clock::now();
  absl::StatusOr<AssetDirectory> assets = LoadAssetDirectory(dir);
  if (!assets.ok() && assets.status().code() == absl::StatusCode::kNotFound) {
    if (!build_if_empty) {
      return absl::FailedPreconditionError(
          absl::StrCat("asset directory ", dir, " is empty; run aura-build cast --out ", dir));
    }
    spdlog::info("assets: no {} file in {}; building the built-in cast there first",
                 kAssetExtension, dir);
    if (absl::Status s = BuildBuiltInCast(dir); !s.ok()) return s;
    assets = LoadAssetDirectory(dir);
  }
  if (!assets.ok()) return assets.status();

  std::vector<CharacterModelPtr> models;
  for (const auto& [name, model] : assets->characters) {
    spdlog::info("assets: {} ({} skin vertices, {} aura tets)", name, model->body.skin.V.rows(),
                 model->aura.T.rows());
    models.push_back(model);
  }
  auto registry = FromModels(std::move(models));
  if (registry.ok()) {
    spdlog::info("assets: {} characters loaded from {} in {:.2f} s", (*registry)->size(), dir,
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  return registry;
}

}  // namespace aura::server
