#include "core/character/asset_directory.h"

#include <filesystem>
#include <vector>

#include <tbb/parallel_for.h>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "core/asset/asset_file.h"
#include "core/character/character_codec.h"

namespace aura {

absl::StatusOr<CharacterModelPtr> AssetDirectory::Find(const std::string& name) const {
  auto it = characters.find(name);
  if (it != characters.end()) return it->second;
  std::vector<std::string> names;
  for (const auto& [n, _] : characters) names.push_back(n);
  return absl::NotFoundError(absl::StrCat("no character '", name, "' in ", path,
                                          "; there are: ", absl::StrJoin(names, ", ")));
}

absl::StatusOr<CharacterModelPtr> AssetDirectory::FamilyTemplateOf(
    const std::string& family) const {
  // A family's template is the character whose aura the members' share and whose name is the
  // family's template name; built-in templates are called template_<shape>.
  for (const auto& [name, model] : characters) {
    if (model->family == family &&
        (name == family || name.rfind("template_", 0) == 0)) {
      return model;
    }
  }
  return absl::NotFoundError(
      absl::StrCat("no template character of family '", family, "' in ", path,
                   "; rebuild the directory with aura-build"));
}

absl::StatusOr<AssetDirectory> LoadAssetDirectory(const std::string& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    return absl::NotFoundError(absl::StrCat(dir, ": no such asset directory"));
  }
  std::vector<std::string> paths;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (entry.is_regular_file() && entry.path().extension() == kAssetExtension) {
      paths.push_back(entry.path().string());
    }
  }
  if (paths.empty()) {
    return absl::NotFoundError(absl::StrCat(dir, ": no ", kAssetExtension,
                                            " assets; build some with aura-build cast --out ", dir));
  }
  std::sort(paths.begin(), paths.end());
  std::vector<absl::StatusOr<CharacterModelPtr>> loaded(paths.size(),
                                                        absl::UnknownError("not loaded"));
  tbb::parallel_for(size_t{0}, paths.size(),
                    [&](size_t i) { loaded[i] = LoadCharacterModel(paths[i]); });
  AssetDirectory out;
  out.path = dir;
  for (size_t i = 0; i < paths.size(); ++i) {
    if (!loaded[i].ok()) return loaded[i].status();
    const std::string& name = (*loaded[i])->body.name;
    if (!out.characters.emplace(name, *loaded[i]).second) {
      return absl::FailedPreconditionError(
          absl::StrCat(paths[i], ": a second character called '", name, "' in ", dir));
    }
  }
  return out;
}

}  // namespace aura
