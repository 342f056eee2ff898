// aura-bench: timings of Aura's stages, printed as a table or JSON.
//
//   aura-bench frame [--scene hug] [--threads N] [--assets DIR] [--clips DIR] [--json]
//     the run-time stage per frame on a generated two-person scene (built-in characters):
//     per-stage times (skinning, broad phase, narrow phase, IK) and per-frame p50/p99, on one
//     thread and on N threads (default: all cores), with two one-thread baselines of the same
//     run: the narrow phase without temporal coherence, and that for every skin vertex.
//   aura-bench build [--json] [--repeat N]
//     the offline stage: template body and template aura mesh, then each built-in character
//     (body + ARAP fit + weights + parts) on one thread and on all cores, loading the whole
//     cast from its asset files, and peak memory.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <thread>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include "core/body/body_model.h"
#include "core/body/body_shape.h"
#include "core/asset/asset_file.h"
#include "core/character/cast_builder.h"
#include "core/character/asset_directory.h"
#include "core/character/character_codec.h"
#include "core/metrics/timing.h"
#include "core/motion/bvh.h"
#include "core/motion/canonical_clip.h"
#include "core/retarget/retarget_session.h"
#include "core/scene/scene_author.h"
#include "core/scene/scene_kind.h"

namespace aura {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n == 0 ? 0 : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

double PeakRssMiB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;  // Linux reports KiB
}

// Builds every cast member once (bodies included); returns per-character seconds.
std::vector<double> BuildCast(const BodyModel& model, const FamilyTemplate& family,
                              std::vector<CharacterModel>* out, double* wall_s) {
  const auto start = Clock::now();
  std::vector<Body> bodies;
  std::vector<double> body_s;
  for (const BodyShape& shape : BuiltInCast()) {
    const auto t = Clock::now();
    bodies.push_back(model.MakeBody(shape));
    body_s.push_back(Seconds(t));
  }
  std::vector<CharacterBuildTimes> times;
  auto members = BuildFamilyMembers(family, std::move(bodies), nullptr, &times);
  if (!members.ok()) {
    std::fprintf(stderr, "aura-bench: %s\n", std::string(members.status().message()).c_str());
    std::exit(1);
  }
  *out = *std::move(members);
  *wall_s = Seconds(start);
  std::vector<double> seconds;
  for (size_t i = 0; i < times.size(); ++i) seconds.push_back(body_s[i] + times[i].total_s);
  return seconds;
}

int RunBuildBench(bool json, int repeat) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  nlohmann::json result = {{"benchmark", "build"}, {"cores", cores}, {"repeat", repeat}};

  std::vector<double> body_s, aura_s;
  std::unique_ptr<BodyModel> model;
  std::shared_ptr<const FamilyTemplate> family;
  for (int r = 0; r < repeat; ++r) {
    auto t = Clock::now();
    model = std::make_unique<BodyModel>(BodyModel::Build());
    body_s.push_back(Seconds(t));
    t = Clock::now();
    auto f = BuildFamilyTemplate("builtin", model->Template(), AuraOptions{});
    if (!f.ok()) {
      std::fprintf(stderr, "aura-bench: %s\n", std::string(f.status().message()).c_str());
      return 1;
    }
    aura_s.push_back(Seconds(t));
    family = *f;
  }
  result["template"] = {{"body_model_s_median", Median(body_s)},
                        {"aura_s_median", Median(aura_s)},
                        {"total_s_median", Median(body_s) + Median(aura_s)},
                        {"aura_tetrahedra", family->model.aura.NumTets()},
                        {"skin_vertices", family->model.body.skin.V.rows()}};

  std::vector<CharacterModel> cast;
  for (int threads : {1, cores}) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    std::vector<double> per_character, walls;
    for (int r = 0; r < repeat; ++r) {
      double wall = 0;
      auto s = BuildCast(*model, *family, &cast, &wall);
      per_character.insert(per_character.end(), s.begin(), s.end());
      walls.push_back(wall / static_cast<double>(s.size()));
    }
    result[threads == 1 ? "per_character_1_thread" : "per_character_all_cores"] = {
        {"threads", threads},
        {"seconds_median", Median(per_character)},
        {"seconds_max", *std::max_element(per_character.begin(), per_character.end())},
        {"wall_seconds_per_character_median", Median(walls)}};
  }

  const auto dir = std::filesystem::temp_directory_path() /
                   ("aura_bench_cast_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::vector<std::string> paths;
  for (const CharacterModel& m : cast) {
    paths.push_back((dir / (m.body.name + kAssetExtension)).string());
    if (auto s = SaveCharacterModel(m, paths.back()); !s.ok()) {
      std::fprintf(stderr, "aura-bench: %s\n", std::string(s.message()).c_str());
      return 1;
    }
  }
  std::vector<double> load_s;
  uintmax_t bytes = 0;
  for (const auto& p : paths) bytes += std::filesystem::file_size(p);
  for (int r = 0; r < std::max(5, repeat); ++r) {
    const auto t = Clock::now();
    std::vector<CharacterModelPtr> loaded(paths.size());
    tbb::parallel_for(size_t{0}, paths.size(), [&](size_t i) {
      auto m = LoadCharacterModel(paths[i]);
      if (m.ok()) loaded[i] = *m;
    });
    load_s.push_back(Seconds(t));
    for (const auto& m : loaded) {
      if (!m) return 1;
    }
  }
  std::filesystem::remove_all(dir);
  result["load_cast"] = {{"characters", paths.size()},
                         {"bytes", bytes},
                         {"seconds_median", Median(load_s)}};
  result["peak_rss_mib"] = PeakRssMiB();

  if (json) {
    std::cout << result.dump(2) << std::endl;
    return 0;
  }
  std::printf("template body model   %8.3f s (median of %d)\n", Median(body_s), repeat);
  std::printf("template aura mesh    %8.3f s, %d tetrahedra\n", Median(aura_s),
              family->model.aura.NumTets());
  std::printf("per character, 1 thread  %6.3f s median\n",
              result["per_character_1_thread"]["seconds_median"].get<double>());
  std::printf("per character, %d cores  %6.3f s wall per character\n", cores,
              result["per_character_all_cores"]["wall_seconds_per_character_median"].get<double>());
  std::printf("load cast (%zu assets)  %6.3f s median\n", paths.size(), Median(load_s));
  std::printf("peak memory           %8.1f MiB\n", PeakRssMiB());
  return 0;
}

// The characters: from an asset directory, or the built-in cast built in memory.
absl::StatusOr<std::map<std::string, CharacterModelPtr>> LoadCast(const std::string& assets) {
  if (!assets.empty()) {
    absl::StatusOr<AssetDirectory> dir = LoadAssetDirectory(assets);
    if (!dir.ok()) return dir.status();
    return dir->characters;
  }
  absl::StatusOr<BuiltFamily> built = BuildBuiltInCast();
  if (!built.ok()) return built.status();
  std::map<std::string, CharacterModelPtr> cast;
  cast[built->family->model.body.name] =
      std::make_shared<const CharacterModel>(built->family->model);
  for (CharacterModel& m : built->members) {
    const std::string name = m.body.name;
    cast[name] = std::make_shared<const CharacterModel>(std::move(m));
  }
  return cast;
}

nlohmann::json Percentiles(const metrics::PercentileAccumulator& a) {
  const metrics::SampleSummary s = a.Summary();
  return {{"p50", s.p50}, {"p99", s.p99}, {"mean", s.mean}, {"max", s.max}};
}

// Runs every frame of the scene through a session; times in milliseconds.
nlohmann::json TimeSession(const std::array<RuntimeCharacter, 2>& sources,
                           const std::array<RuntimeCharacter, 2>& targets,
                           const scene::AuthoredScene& clip, int threads,
                           bool temporal_coherence = true, const QuerySpacing& query_spacing = {}) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  SessionOptions options;
  options.frame_time_s = clip.frame_time_s;
  options.temporal_coherence = temporal_coherence;
  options.query_spacing = query_spacing;
  auto session = RetargetSession::Create(sources, targets, options);
  if (!session.ok()) return {{"error", std::string(session.status().message())}};
  metrics::PercentileAccumulator skinning, broad, narrow, ik, frame, points, iterations;
  const size_t n = clip.poses[0].size();
  for (size_t f = 0; f < n; ++f) {
    const FrameResult& r = (*session)->Process({clip.poses[0][f], clip.poses[1][f]});
    skinning.Add(1e3 * r.times.skinning_s);
    broad.Add(1e3 * r.times.broad_phase_s);
    narrow.Add(1e3 * r.times.narrow_phase_s);
    ik.Add(1e3 * r.times.ik_s);
    frame.Add(1e3 * r.times.total_s);
    points.Add(r.interaction_points);
    iterations.Add(r.ik.iterations);
  }
  return {{"threads", threads},
          {"temporal_coherence", temporal_coherence},
          {"frames", n},
          {"interaction_points", Percentiles(points)},
          {"ik_iterations", Percentiles(iterations)},
          {"stage_ms",
           {{"skinning", Percentiles(skinning)},
            {"broad_phase", Percentiles(broad)},
            {"narrow_phase", Percentiles(narrow)},
            {"ik", Percentiles(ik)}}},
          {"per_frame_ms", Percentiles(frame)}};
}

// The clip pair aura-scene wrote to `dir` (a.bvh, b.bvh) as an authored scene.
absl::StatusOr<scene::AuthoredScene> ReadClips(const std::string& dir) {
  scene::AuthoredScene out;
  for (int i = 0; i < 2; ++i) {
    const std::string path = (std::filesystem::path(dir) / (i == 0 ? "a.bvh" : "b.bvh")).string();
    absl::StatusOr<BvhClip> clip = ReadBvhFile(path);
    if (!clip.ok()) return clip.status();
    absl::StatusOr<CanonicalMotion> motion = ReadCanonicalClip(*clip);
    if (!motion.ok()) return motion.status();
    out.poses[i] = std::move(motion->poses);
    out.frame_time_s = motion->frame_time_s;
  }
  if (out.poses[0].size() != out.poses[1].size()) {
    return absl::InvalidArgumentError(dir + ": a.bvh and b.bvh differ in length");
  }
  return out;
}

int RunFrameBench(const std::string& scene_name, int threads, const std::string& assets,
                  const std::string& clips_dir, bool json) {
  const std::optional<scene::SceneKind> kind = scene::SceneKindByName(scene_name);
  if (!kind) {
    std::fprintf(stderr, "aura-bench: unknown scene '%s'\n", scene_name.c_str());
    return 2;
  }
  absl::StatusOr<std::map<std::string, CharacterModelPtr>> cast = LoadCast(assets);
  if (!cast.ok()) {
    std::fprintf(stderr, "aura-bench: %s\n", std::string(cast.status().message()).c_str());
    return 1;
  }
  auto character = [&](const std::string& name) { return MakeRuntimeCharacter(cast->at(name)); };
  const std::array<RuntimeCharacter, 2> sources = {character("average_man"),
                                                   character("average_woman")};
  const std::array<RuntimeCharacter, 2> targets = {character("tall"), character("heavy")};
  absl::StatusOr<scene::AuthoredScene> clip =
      clips_dir.empty() ? scene::AuthorScene(*kind, sources) : ReadClips(clips_dir);
  if (!clip.ok()) {
    std::fprintf(stderr, "aura-bench: %s\n", std::string(clip.status().message()).c_str());
    return 1;
  }
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const QuerySpacing every_vertex{0, 0};
  // How much of each source skin the narrow phase locates (collision_model.h).
  nlohmann::json query_vertices = nlohmann::json::array();
  for (const RuntimeCharacter& c : sources) {
    int n = 0, hands = 0;
    for (int p = 0; p < kNumBodyParts; ++p) {
      const int k = static_cast<int>(c.collision->query_vertices->parts[p].size());
      n += k;
      if (p == kPartLeftHand || p == kPartRightHand) hands += k;
    }
    query_vertices.push_back(
        {{"query", n}, {"of_which_hands", hands}, {"skin", c.collision->num_skin_vertices}});
  }
  nlohmann::json result = {
      {"benchmark", "frame"},
      {"source_query_vertices", query_vertices},
      {"scene", scene_name},
      {"sources", {"average_man", "average_woman"}},
      {"targets", {"tall", "heavy"}},
      {"one_thread", TimeSession(sources, targets, *clip, 1)},
      // Baselines of the same run: every frame located from scratch, and
      // that for every skin vertex (no query subset).
      {"one_thread_without_coherence",
       TimeSession(sources, targets, *clip, 1, /*temporal_coherence=*/false)},
      {"one_thread_every_vertex_without_coherence",
       TimeSession(sources, targets, *clip, 1,
                   /*temporal_coherence=*/false, every_vertex)},
      {"all_threads", TimeSession(sources, targets, *clip, threads > 0 ? threads : cores)}};
  if (json) {
    std::cout << result.dump(2) << std::endl;
    return 0;
  }
  for (const char* key : {"one_thread", "one_thread_without_coherence",
                          "one_thread_every_vertex_without_coherence", "all_threads"}) {
    const auto& r = result[key];
    std::printf("%-41s threads %d: per frame p50 %.2f ms, p99 %.2f ms (narrow p50 %.2f ms, "
                "ik p50 %.2f ms, %g points)\n",
                key, r["threads"].get<int>(), r["per_frame_ms"]["p50"].get<double>(),
                r["per_frame_ms"]["p99"].get<double>(),
                r["stage_ms"]["narrow_phase"]["p50"].get<double>(),
                r["stage_ms"]["ik"]["p50"].get<double>(),
                r["interaction_points"]["p50"].get<double>());
  }
  return 0;
}

}  // namespace
}  // namespace aura

int main(int argc, char** argv) {
  CLI::App app{"aura-bench: timings of Aura's stages"};
  app.require_subcommand(1);
  bool json = false;
  int repeat = 1;
  CLI::App* build = app.add_subcommand("build", "the offline stage: template and cast");
  build->add_flag("--json", json, "print JSON");
  build->add_option("--repeat", repeat, "repetitions (medians are reported)")
      ->check(CLI::PositiveNumber);
  std::string scene = "hug", assets;
  int threads = 0;
  CLI::App* frame = app.add_subcommand("frame", "the run-time stage per frame on a scene");
  frame->add_option("--scene", scene, "scene kind (aura-scene --list)");
  frame->add_option("--threads", threads, "threads for the parallel run (default: all cores)")
      ->check(CLI::NonNegativeNumber);
  frame->add_option("--assets", assets, "asset directory (default: build the cast in memory)");
  std::string clips;
  frame->add_option("--clips", clips,
                    "read the scene from DIR/a.bvh and DIR/b.bvh (aura-scene --out DIR on "
                    "average_man and average_woman) instead of authoring it")
      ->check(CLI::ExistingDirectory);
  frame->add_flag("--json", json, "print JSON");
  CLI11_PARSE(app, argc, argv);
  if (*build) return aura::RunBuildBench(json, repeat);
  if (*frame) return aura::RunFrameBench(scene, threads, assets, clips, json);
  return 2;
}
