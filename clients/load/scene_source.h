// Source clips for aura-load: a BVH pair given on the command line, or one of the authored
// contact scenes (aura-scene --kind KIND), generated once per kind and frame rate into a cache directory by running the
// aura-scene program that is installed beside aura-load, then reused by every later run.
#pragma once

#include <array>
#include <string>

#include "absl/status/statusor.h"

namespace aura::load {

struct SceneRequest {
  std::string kind;        // hug, shoulder-rub, handshake, punch
  std::string cache_dir;   // receives <kind>-<fps>fps/{a,b}.bvh
  std::string assets_dir;  // passed to aura-scene; empty: it builds the cast in memory (slow)
  std::string scene_tool;  // path of aura-scene; empty: beside this executable
  double seconds = 4;
  double fps = 30;  // authored at the load's frame rate, so the motion plays at its own speed
};

// The two BVH paths of the scene, generating them first if the cache has none.
absl::StatusOr<std::array<std::string, 2>> SceneClips(const SceneRequest& request);

}  // namespace aura::load
