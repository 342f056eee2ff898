// aura-bench: timings of Aura's stages, printed as a table or JSON.
//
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
#include <thread>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include "core/body/body_model.h"
#include "core/body/body_shape.h"
#include "core/asset/asset_file.h"
#include "core/character/cast_builder.h"
#include "core/character/character_codec.h"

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
  CLI11_PARSE(app, argc, argv);
  if (*build) return aura::RunBuildBench(json, repeat);
  return 2;
}
