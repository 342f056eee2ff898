#include "core/scene/scene_kind.h"

#include <array>

namespace aura::scene {
namespace {

constexpr std::array<SceneKindInfo, 4> kKinds = {{
    {SceneKind::kShoulderRub, "shoulder-rub",
     "A's right palm rests on B's left shoulder and rubs back and forth along it"},
    {SceneKind::kHug, "hug",
     "both step in and put their arms around each other's back (right arm high, left low), "
     "chests about 2.5 cm apart"},
    {SceneKind::kHandshake, "handshake",
     "the right hands meet between the actors, palm to palm, and pump up and down"},
    {SceneKind::kPunch, "punch",
     "A's right fist travels to B's belly, touches, retracts, then to B's chest"},
}};

}  // namespace

std::span<const SceneKindInfo> SceneKinds() { return kKinds; }

std::string_view SceneKindName(SceneKind kind) { return kKinds[static_cast<int>(kind)].name; }

std::optional<SceneKind> SceneKindByName(std::string_view name) {
  for (const SceneKindInfo& info : kKinds) {
    if (info.name == name) return info.kind;
  }
  return std::nullopt;
}

}  // namespace aura::scene
