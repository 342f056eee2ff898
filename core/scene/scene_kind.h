// The kinds of two-person test scene that aura-scene authors: contact-rich source clips for the
// retargeting tests and the README demo, after the paper's experiments (section 7: shoulder
// rubbing, boxing, a hugging pose).
#pragma once

#include <optional>
#include <span>
#include <string_view>

namespace aura::scene {

enum class SceneKind { kShoulderRub, kHug, kHandshake, kPunch };

struct SceneKindInfo {
  SceneKind kind;
  std::string_view name;         // the --kind spelling, e.g. "shoulder-rub"
  std::string_view description;  // one line for --list
};

// Every kind, in a fixed order (the order of the enum).
std::span<const SceneKindInfo> SceneKinds();

std::string_view SceneKindName(SceneKind kind);
std::optional<SceneKind> SceneKindByName(std::string_view name);

}  // namespace aura::scene
