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

inline RuntimeCharacter MakeRuntimeCharacter(CharacterModelPtr model,
                                             const CollisionModelOptions& options = {}) {
  RuntimeCharacter c{std::move(model), nullptr};
  c.collision = BuildCollisionModel(*c.model, options);
  return c;
}

}  // namespace aura
