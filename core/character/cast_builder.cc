#include "core/character/cast_builder.h"

#include <algorithm>
#include <atomic>
#include <filesystem>

#include <tbb/parallel_for.h>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "core/asset/asset_file.h"
#include "core/body/body_model.h"
#include "core/body/body_shape.h"
#include "core/character/character_codec.h"
#include "core/character/character_summary.h"

namespace aura {

absl::StatusOr<std::vector<CharacterModel>> BuildFamilyMembers(
    const FamilyTemplate& family, std::vector<Body> members, const ProgressFn& progress,
    std::vector<CharacterBuildTimes>* times_out, MemberFits* fits) {
  std::vector<CharacterModel> models(members.size());
  std::vector<CharacterBuildTimes> all_times(members.size());
  std::vector<absl::Status> errors(members.size());
  std::vector<MemberAuraFit> member_fits(members.size());
  const auto kept = [&](size_t i) -> const MemberAuraFit* {
    return fits && i < fits->kept.size() ? &fits->kept[i] : nullptr;
  };
  std::atomic<int> done{0};
  tbb::parallel_for(size_t{0}, members.size(), [&](size_t i) {
    const std::string name = members[i].name;
    CharacterBuildTimes& times = all_times[i];
    absl::StatusOr<CharacterModel> model =
        BuildCharacterModel(family, std::move(members[i]), &times, &member_fits[i], kept(i));
    if (!model.ok()) {
      errors[i] = model.status();
      return;
    }
    models[i] = std::move(*model);
    if (progress) {
      progress(absl::StrFormat("[%d/%d] %s: aura fit %.2f s, weights %.2f s, parts %.2f s, "
                               "total %.2f s",
                               ++done, models.size(), name, times.aura_fit_s, times.weights_s,
                               times.parts_s, times.total_s));
    }
  });
  if (fits) {
    std::vector<int>& bad = fits->bad_tets;
    bad.clear();
    const absl::Status* first = nullptr;
    for (size_t i = 0; i < errors.size(); ++i) {
      if (errors[i].ok()) continue;
      const std::vector<int>& member_bad = member_fits[i].bad_tets;
      if (member_bad.empty()) {  // not a fit that left bad tets: that error, no union
        bad.clear();
        first = &errors[i];
        break;
      }
      if (!first) first = &errors[i];
      bad.insert(bad.end(), member_bad.begin(), member_bad.end());
    }
    std::sort(bad.begin(), bad.end());
    bad.erase(std::unique(bad.begin(), bad.end()), bad.end());
    fits->fits = std::move(member_fits);
    if (first) return *first;
  }
  for (const absl::Status& e : errors) {
    if (!e.ok()) return e;
  }
  if (times_out) *times_out = std::move(all_times);
  return models;
}

absl::StatusOr<BuiltFamily> BuildBuiltInCast(const AuraOptions& options,
                                             const ProgressFn& progress) {
  if (progress) progress("body model: building the template body");
  const BodyModel model = BodyModel::Build(progress);
  auto family = BuildFamilyTemplate("builtin", model.Template(), options, progress);
  if (!family.ok()) return family.status();
  std::vector<Body> bodies;
  for (const BodyShape& shape : BuiltInCast()) bodies.push_back(model.MakeBody(shape));
  if (progress) progress(absl::StrCat("template ready; building ", bodies.size(), " characters"));
  auto members = BuildFamilyMembers(**family, std::move(bodies), progress);
  if (!members.ok()) return members.status();
  return BuiltFamily{*std::move(family), *std::move(members)};
}

absl::StatusOr<nlohmann::json> SaveFamily(const BuiltFamily& built, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return absl::UnavailableError(absl::StrCat("cannot create ", dir, ": ", ec.message()));
  const FamilyTemplate& family = *built.family;
  nlohmann::json summary = {{"family", family.family},
                            {"template", family.model.body.name},
                            {"template_build_seconds", family.build_seconds},
                            {"aura_offset_m", family.model.aura_offset_m},
                            {"characters", nlohmann::json::array()}};
  auto save = [&](const CharacterModel& m) -> absl::Status {
    const std::string path =
        (std::filesystem::path(dir) / (m.body.name + kAssetExtension)).string();
    if (absl::Status s = SaveCharacterModel(m, path); !s.ok()) return s;
    summary["characters"].push_back(ToJson(Summarize(m)));
    return absl::OkStatus();
  };
  if (absl::Status s = save(family.model); !s.ok()) return s;
  for (const CharacterModel& m : built.members) {
    if (absl::Status s = save(m); !s.ok()) return s;
  }
  return summary;
}

}  // namespace aura
