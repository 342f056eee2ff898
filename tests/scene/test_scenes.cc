#include "tests/scene/test_scenes.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "absl/strings/str_cat.h"
#include "core/character/character_codec.h"

namespace aura::testing_scene {
namespace {

using nlohmann::json;
using scene::AuthoredScene;
using scene::SceneKind;

const char* CastOverride() { return std::getenv("AURA_SCENE_CAST_DIR"); }

std::string CachePath(const std::string& dir, SceneKind kind) {
  return dir + "/" + std::string(scene::SceneKindName(kind)) + ".json";
}

// JSON has no infinity (a region out of reach is infinitely far): such doubles go as strings.
json Number(double d) { return std::isfinite(d) ? json(d) : json(std::to_string(d)); }
double NumberFrom(const json& j) {
  return j.is_string() ? std::stod(j.get<std::string>()) : j.get<double>();
}

json PoseToJson(const Pose& p) {
  json j = json::array({p.root_position.x(), p.root_position.y(), p.root_position.z()});
  for (const Eigen::Quaterniond& q : p.local_rotations) {
    for (double c : {q.w(), q.x(), q.y(), q.z()}) j.push_back(c);
  }
  return j;
}

Pose PoseFromJson(const json& j) {
  Pose p;
  p.root_position = Eigen::Vector3d(j[0], j[1], j[2]);
  for (int k = 0; k < kNumJoints; ++k) {
    const size_t i = 3 + 4 * static_cast<size_t>(k);
    p.local_rotations[k] = Eigen::Quaterniond(j[i], j[i + 1], j[i + 2], j[i + 3]);
  }
  return p;
}

json SceneToJson(const AuthoredScene& s) {
  json j;
  j["kind"] = std::string(scene::SceneKindName(s.kind));
  j["frame_time_s"] = s.frame_time_s;
  j["author_seconds"] = s.author_seconds;
  for (int i = 0; i < 2; ++i) {
    json& poses = j["poses"][i] = json::array();
    for (const Pose& p : s.poses[i]) poses.push_back(PoseToJson(p));
  }
  j["contact_phase"] = json::array();
  for (bool b : s.contact_phase) j["contact_phase"].push_back(b);
  j["contact"] = json::array();
  for (const scene::FrameContact& c : s.contact) {
    json regions = json::array();
    for (double d : c.region_distance_m) regions.push_back(Number(d));
    j["contact"].push_back({{"region_distance_m", regions},
                            {"contact_distance_m", Number(c.contact_distance_m)},
                            {"penetration_m", Number(c.penetration_m)}});
  }
  j["ik_iterations"] = s.ik_iterations;
  return j;
}

AuthoredScene SceneFromJson(SceneKind kind, const json& j) {
  AuthoredScene s;
  s.kind = kind;
  s.frame_time_s = j.at("frame_time_s");
  s.author_seconds = j.at("author_seconds");
  for (int i = 0; i < 2; ++i) {
    for (const json& p : j.at("poses")[i]) s.poses[i].push_back(PoseFromJson(p));
  }
  for (const json& b : j.at("contact_phase")) s.contact_phase.push_back(b.get<bool>());
  for (const json& c : j.at("contact")) {
    scene::FrameContact contact;
    for (const json& d : c.at("region_distance_m"))
      contact.region_distance_m.push_back(NumberFrom(d));
    contact.contact_distance_m = NumberFrom(c.at("contact_distance_m"));
    contact.penetration_m = NumberFrom(c.at("penetration_m"));
    s.contact.push_back(std::move(contact));
  }
  s.ik_iterations = j.at("ik_iterations").get<std::vector<int>>();
  return s;
}

absl::StatusOr<AuthoredScene> Author(SceneKind kind) {
  scene::AuthorOptions options;
  options.fps = kFps;
  options.seconds = kSeconds;
  if (!Actors()[0].model || !Actors()[1].model) {
    return absl::FailedPreconditionError("test cast not loadable");
  }
  return scene::AuthorScene(kind, Actors(), options);
}

}  // namespace

const std::array<RuntimeCharacter, 2>& Actors() {
  static const std::array<RuntimeCharacter, 2> actors = [] {
    std::array<RuntimeCharacter, 2> a;
    const std::string dir = CastOverride() ? CastOverride() : AURA_TEST_CAST_DIR;
    const char* names[2] = {"average_man", "average_woman"};
    for (int i = 0; i < 2; ++i) {
      auto model = LoadCharacterModel(dir + "/" + names[i] + ".aura");
      if (!model.ok()) {
        ADD_FAILURE() << model.status();
        return std::array<RuntimeCharacter, 2>{};
      }
      a[i] = MakeRuntimeCharacter(*model);
    }
    return a;
  }();
  return actors;
}

const AuthoredScene& TestScene(SceneKind kind) {
  static std::map<SceneKind, AuthoredScene> scenes;
  auto it = scenes.find(kind);
  if (it != scenes.end()) return it->second;
  AuthoredScene s;
  const char* dir = std::getenv("AURA_TEST_SCENE_DIR");
  if (dir && !CastOverride()) {
    std::ifstream in(CachePath(dir, kind));
    EXPECT_TRUE(in) << "no " << CachePath(dir, kind) << " (the author_test_scene fixture)";
    if (in) s = SceneFromJson(kind, json::parse(in));
  } else {
    absl::StatusOr<AuthoredScene> authored = Author(kind);
    EXPECT_TRUE(authored.ok()) << authored.status();
    if (authored.ok()) s = *std::move(authored);
  }
  return scenes.emplace(kind, std::move(s)).first->second;
}

absl::Status AuthorAndWriteTestScene(SceneKind kind, const std::string& dir) {
  absl::StatusOr<AuthoredScene> s = Author(kind);
  if (!s.ok()) return s.status();
  std::filesystem::create_directories(dir);
  const std::string path = CachePath(dir, kind);
  const std::string scratch = absl::StrCat(path, ".", ::getpid());
  {
    std::ofstream out(scratch);
    out << SceneToJson(*s);
    if (!out) return absl::InternalError(absl::StrCat("cannot write ", scratch));
  }
  std::filesystem::rename(scratch, path);
  return absl::OkStatus();
}

}  // namespace aura::testing_scene
