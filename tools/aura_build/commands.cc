#include "tools/aura_build/commands.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>

#include "absl/strings/str_format.h"
#include "core/character/cast_builder.h"
#include "core/character/character_codec.h"
#include "core/character/character_export.h"
#include "core/character/character_summary.h"
#include "core/character/family_fit.h"
#include "core/io/family.h"

namespace aura::tools {
namespace {

using Clock = std::chrono::steady_clock;

// Progress goes to stderr with the elapsed time, so stdout stays clean for --json.
class Progress {
 public:
  Progress() : start_(Clock::now()) {}
  void operator()(std::string_view message) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::fprintf(stderr, "[%6.1f s] %.*s\n",
                 std::chrono::duration<double>(Clock::now() - start_).count(),
                 static_cast<int>(message.size()), message.data());
  }
  ProgressFn Fn() {
    return [this](std::string_view m) { (*this)(m); };
  }

 private:
  std::mutex mutex_;
  Clock::time_point start_;
};

int Fail(const std::string& message) {
  std::fprintf(stderr, "aura-build: error: %s\n", message.c_str());
  return 1;
}
int Fail(const absl::Status& status) { return Fail(std::string(status.message())); }

AuraOptions OptionsWithOffset(double offset_m) {
  AuraOptions options;
  if (offset_m > 0) options.offset_m = offset_m;
  return options;
}

// Saves a built family into out_dir and prints/writes its summary.
int SaveAndReport(const BuiltFamily& built, const std::string& out_dir, bool json,
                  const std::string& summary_path, Progress& progress) {
  absl::StatusOr<nlohmann::json> summary = SaveFamily(built, out_dir);
  if (!summary.ok()) return Fail(summary.status());
  progress("saved " + std::to_string(built.members.size() + 1) + " assets in " + out_dir);
  if (json) std::cout << summary->dump(2) << std::endl;
  if (!summary_path.empty()) {
    std::ofstream out(summary_path, std::ios::trunc);
    out << summary->dump(2) << '\n';
    if (!out.flush()) return Fail("cannot write " + summary_path);
  }
  return 0;
}

}  // namespace

int RunCast(const CastArgs& args) {
  Progress progress;
  absl::StatusOr<BuiltFamily> built = BuildBuiltInCast(OptionsWithOffset(args.offset_m),
                                                       progress.Fn());
  if (!built.ok()) return Fail(built.status());
  return SaveAndReport(*built, args.out_dir, args.json, args.summary_path, progress);
}

int RunFamily(const FamilyArgs& args) {
  Progress progress;
  progress("importing " + std::to_string(args.gltf_paths.size()) + " glTF files");
  ImportOptions options;
  options.joint_map_file = args.joint_map;
  auto imported = ImportGltfFamily(args.gltf_paths, options);
  if (!imported.ok()) return Fail(imported.status());
  for (const ImportReport& r : imported->reports) {
    char line[512];
    std::snprintf(line, sizeof line,
                  "%s: joint table %s, %d joints folded, %d vertices welded, %d holes closed "
                  "(%d vertices, %d triangles added), %zu warnings",
                  r.file.c_str(), r.joint_table.c_str(), static_cast<int>(r.folded.size()),
                  r.vertices_welded, r.holes.holes_closed, r.holes.vertices_added,
                  r.holes.triangles_added, r.warnings.size());
    progress(line);
    for (const std::string& w : r.warnings) progress("  warning: " + w);
  }
  std::vector<Body> bodies = std::move(imported->bodies);
  Body template_body = std::move(bodies.front());
  bodies.erase(bodies.begin());
  const std::string family_name = template_body.name;
  // Real scans and sculpted meshes have creases finer than the crease layer can always open
  // (ears, lips, between toes). Tets left with four skin vertices are kept, and every member's
  // fit below still refuses any inverted or degenerate tet, so the guarantee holds per
  // character.
  AuraOptions aura_options = OptionsWithOffset(args.offset_m);
  aura_options.allow_all_skin_tets = true;
  // Their skins resolve sub-millimetre detail (edges from 0.3 mm), so the tets there are
  // legitimately tiny and flatter where a fine skin meets a coarse offset surface: the
  // acceptance bounds are relaxed accordingly (barycentric lookups stay well posed).
  aura_options.min_tet_volume_m3 = 1e-14;
  // Their creases also slide between members (the toes), which a tet holding skin vertices of
  // both sides of a gap cannot follow (crease_layer.h); splitting those tets' chords halves
  // tets that are flat already (MakeHuman man: 0.41 deg at worst).
  aura_options.split_skin_chords = true;
  aura_options.min_dihedral_deg = 0.4;
  auto family =
      BuildFamilyTemplate(family_name, std::move(template_body), aura_options, progress.Fn());
  if (!family.ok()) return Fail(family.status());
  // Members whose skins arrange a narrow gap differently from the template's (the MakeHuman
  // woman's toes against the man's) leave tets there that no fit keeps: those are removed
  // from the template, and so from every member (family_fit.h).
  GapPruningReport pruning;
  auto fitted = BuildFamilyPruningGaps(*family, std::move(bodies), GapPruningOptions{},
                                       progress.Fn(), &pruning);
  if (!fitted.ok()) return Fail(fitted.status());
  if (pruning.pruned_tets > 0) {
    progress(
        absl::StrFormat("removed %d tets from narrow skin gaps in %d round%s; every member "
                        "fitted",
                        pruning.pruned_tets, pruning.rounds, pruning.rounds == 1 ? "" : "s"));
  }
  return SaveAndReport(*fitted, args.out_dir, args.json, args.summary_path, progress);
}

int RunExport(const std::string& asset, const std::string& prefix) {
  auto model = LoadCharacterModel(asset);
  if (!model.ok()) return Fail(model.status());
  std::vector<std::string> written;
  if (absl::Status s = ExportCharacter(**model, prefix, &written); !s.ok()) {
    return Fail(s);
  }
  for (const std::string& path : written) std::cout << path << '\n';
  return 0;
}

int RunInspect(const std::string& asset, bool json) {
  auto model = LoadCharacterModel(asset);
  if (!model.ok()) return Fail(model.status());
  const CharacterSummary s = Summarize(**model);
  if (json) {
    std::cout << ToJson(s).dump(2) << std::endl;
    return 0;
  }
  std::printf(
      "%s (%s family)\n  height %.3f m, mass %.1f kg\n  skin: %d vertices, %d triangles\n"
      "  aura: %d vertices, %d tetrahedra (%d pruned from narrow gaps, leaving %d skin "
      "triangles without a tet), min signed volume %.3g m^3, %s\n"
      "  built in %.2f s\n",
      s.name.c_str(), s.family.c_str(), s.height_m, s.mass_kg, s.skin_vertices, s.skin_triangles,
      s.aura_vertices, s.aura_tetrahedra, s.aura_pruned_tetrahedra, s.skin_triangles_without_tet,
      s.min_signed_tet_volume_m3, s.watertight ? "watertight" : "NOT watertight", s.build_seconds);
  return 0;
}

}  // namespace aura::tools
