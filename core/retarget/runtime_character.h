// A character ready for the run-time stage: its immutable model plus the collision data
// derived from it. Built once per character (at load) and shared by every stream.
#pragma once

#include <memory>

#include "core/character/character_model.h"
#include "core/collision/collision_model.h"

namespace aura {

struct RuntimeCharacter {
  CharacterModelPtr model;
  CollisionModelPtr collision;
};

// The collision model holds the query vertices at the default spacing; a session at another
// spacing chooses its own when it opens (SessionOptions::query_spacing).
inline RuntimeCharacter MakeRuntimeCharacter(CharacterModelPtr model) {
  RuntimeCharacter c{std::move(model), nullptr};
  c.collision = BuildCollisionModel(*c.model);
  return c;
}

}  // namespace aura
