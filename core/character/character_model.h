// A character model: everything the run-time needs about one character, built offline and
// immutable afterwards. Every stream shares one model through a shared_ptr<const>, and
// per-stream state lives in workspaces, never here.
#pragma once

#include <array>
#include <memory>
#include <string>

#include "core/aura/aura_mesh.h"
#include "core/aura/body_parts.h"
#include "core/body/body.h"

namespace aura {

struct CharacterModel {
  Body body;                 // name, skeleton, skin, skin weights, height, mass
  AuraMesh aura;             // shares the family template's topology
  double aura_offset_m = 0;  // offset distance d of the template's outer boundary
  // Per body part, in its bone's frame: `inner` holds the part's skin and `outer` all its aura
  // vertices in every sampled plausible pose (broad phase, paper section 5.1).
  PartCylinders cylinders;
  std::string family;        // "builtin" or the glTF family's template name
  double build_seconds = 0;  // wall time to build this character (template excluded)
};

using CharacterModelPtr = std::shared_ptr<const CharacterModel>;

}  // namespace aura
