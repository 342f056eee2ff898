// aura-scene: authors a contact-rich two-person source clip on two built-in characters with
// the engine's own IK (core/scene/scene_author.h) and writes DIR/a.bvh and DIR/b.bvh.
//
//   aura-scene --kind shoulder-rub|hug|handshake|punch --out DIR [--assets DIR] [--fps 30]
//              [--seconds 4] [--actors average_man average_woman] [--json]
//   aura-scene --list
//
// --assets: a directory of <name>.aura files (aura-build cast --out DIR); without it the
// two actors are built first from the parametric body model (a minute or two; --save-assets
// DIR keeps them for the next run).
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/body/body_model.h"
#include "core/body/body_shape.h"
#include "core/character/cast_builder.h"
#include "core/character/character_builder.h"
#include "core/character/character_codec.h"
#include "core/scene/scene_output.h"

namespace {

using aura::CharacterModelPtr;

// The two actors: from DIR/<name>.aura, or (no --assets) built from the parametric body
// model against the built-in template aura (only these two members; aura_offset_m > 0
// overrides the aura offset d). Saved as DIR/<name>.aura when save_dir is given.
absl::StatusOr<std::array<CharacterModelPtr, 2>> LoadActors(const std::string& assets,
                                                            const std::vector<std::string>& names,
                                                            double aura_offset_m,
                                                            const std::string& save_dir) {
  std::array<CharacterModelPtr, 2> out;
  if (!assets.empty()) {
    for (int i = 0; i < 2; ++i) {
      auto model = aura::LoadCharacterModel(assets + "/" + names[i] + ".aura");
      if (!model.ok()) return model.status();
      out[i] = *model;
    }
    return out;
  }
  std::fprintf(stderr, "aura-scene: no --assets; building %s and %s (a minute or two)\n",
               names[0].c_str(), names[1].c_str());
  const aura::BodyModel body_model = aura::BodyModel::Build();
  aura::AuraOptions options;
  if (aura_offset_m > 0) options.offset_m = aura_offset_m;
  auto family = aura::BuildFamilyTemplate("builtin", body_model.Template(), options);
  if (!family.ok()) return family.status();
  std::vector<aura::Body> bodies;
  for (const std::string& name : names) {
    bool found = false;
    for (const aura::BodyShape& shape : aura::BuiltInCast()) {
      if (shape.name == name) bodies.push_back(body_model.MakeBody(shape)), found = true;
    }
    if (!found) return absl::NotFoundError("no built-in character named " + name);
  }
  auto members = aura::BuildFamilyMembers(**family, std::move(bodies));
  if (!members.ok()) return members.status();
  for (int i = 0; i < 2; ++i) {
    out[i] = std::make_shared<const aura::CharacterModel>((*members)[i]);
    if (!save_dir.empty()) {
      std::filesystem::create_directories(save_dir);
      const absl::Status saved =
          aura::SaveCharacterModel(*out[i], save_dir + "/" + names[i] + ".aura");
      if (!saved.ok()) return saved;
    }
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Author a two-person contact scene as two BVH clips"};
  std::string kind_name, out_dir, assets;
  double fps = 30, seconds = 4;
  std::vector<std::string> actors = {"average_man", "average_woman"};
  std::string save_assets, positions_layout;
  double aura_offset = 0;
  bool list = false, json = false, per_frame = false;
  app.add_option("--kind", kind_name, "shoulder-rub, hug, handshake or punch (see --list)");
  app.add_option("--out", out_dir, "output directory for a.bvh and b.bvh");
  app.add_option("--assets", assets, "directory of <name>.aura character files");
  app.add_option("--fps", fps, "frames per second")->check(CLI::Range(1.0, 240.0));
  app.add_option("--seconds", seconds, "clip length")->check(CLI::Range(1.0, 60.0));
  app.add_option("--actors", actors, "characters of A and B")->expected(2);
  app.add_option("--save-assets", save_assets, "without --assets: save the built actors here");
  app.add_option("--aura-offset", aura_offset, "without --assets: aura offset d, metres")
      ->check(CLI::Range(0.03, 0.5));
  app.add_option("--positions", positions_layout,
                 "also write a.csv and b.csv: the joint positions a capture rig of this layout "
                 "(kinect-v2, azure-kinect) would record (aura-retarget reads them)");
  app.add_flag("--list", list, "name the scene kinds and exit");
  app.add_flag("--json", json, "print a JSON summary (contact and penetration figures)");
  app.add_flag("--per-frame", per_frame, "with --json: per-frame contact and penetration (cm)");
  CLI11_PARSE(app, argc, argv);

  if (list) {
    for (const auto& info : aura::scene::SceneKinds()) {
      std::printf("%-13s %s\n", std::string(info.name).c_str(),
                  std::string(info.description).c_str());
    }
    return 0;
  }
  const auto kind = aura::scene::SceneKindByName(kind_name);
  if (!kind) {
    std::fprintf(stderr, "aura-scene: unknown --kind '%s' (see --list)\n", kind_name.c_str());
    return 2;
  }
  if (out_dir.empty()) {
    std::fprintf(stderr, "aura-scene: --out DIR is required\n");
    return 2;
  }
  const aura::PositionLayout* layout = nullptr;
  if (!positions_layout.empty()) {
    const auto found = aura::FindPositionLayout(positions_layout);
    if (!found.ok()) {
      std::fprintf(stderr, "aura-scene: --positions: %s\n", std::string(found.status().message()).c_str());
      return 2;
    }
    layout = *found;
  }
  const auto models = LoadActors(assets, actors, aura_offset, save_assets);
  if (!models.ok()) {
    std::fprintf(stderr, "aura-scene: %s\n", std::string(models.status().message()).c_str());
    return 1;
  }
  const std::array<aura::RuntimeCharacter, 2> runtime = {aura::MakeRuntimeCharacter((*models)[0]),
                                                         aura::MakeRuntimeCharacter((*models)[1])};
  aura::scene::AuthorOptions options;
  options.fps = fps;
  options.seconds = seconds;
  const auto scene = aura::scene::AuthorScene(*kind, runtime, options);
  if (!scene.ok()) {
    std::fprintf(stderr, "aura-scene: %s\n", std::string(scene.status().message()).c_str());
    return 2;
  }
  const absl::Status written = aura::scene::WriteSceneClips(
      *scene, {&(*models)[0]->body.skeleton, &(*models)[1]->body.skeleton}, out_dir, layout);
  if (!written.ok()) {
    std::fprintf(stderr, "aura-scene: %s\n", std::string(written.message()).c_str());
    return 1;
  }
  const aura::scene::SceneSummary summary = aura::scene::Summarize(*scene);
  if (json) {
    nlohmann::json j = aura::scene::SummaryJson(*scene, summary);
    j["actors"] = actors;
    j["out"] = out_dir;
    if (per_frame) {
      for (const aura::scene::FrameContact& c : scene->contact) {
        j["contact_distance_cm"].push_back(std::round(c.contact_distance_m * 1e4) / 100);
        j["penetration_cm"].push_back(std::round(c.penetration_m * 1e4) / 100);
      }
      for (bool b : scene->contact_phase) j["contact_phase"].push_back(b ? 1 : 0);
    }
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf(
        "%s: %d frames, contact %.0f%% of %d contact-phase frames, max penetration %.2f cm, "
        "%.1f s -> %s/a.bvh, b.bvh\n",
        kind_name.c_str(), summary.frames, 100 * summary.contact_fraction,
        summary.contact_phase_frames, 100 * summary.max_penetration_m, summary.author_seconds,
        out_dir.c_str());
  }
  return 0;
}
