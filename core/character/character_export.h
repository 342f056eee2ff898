// Plain-text exports of a character for outside tools: the rest skin as Wavefront OBJ, the
// aura mesh in TetGen's .node/.ele format, and the skeleton as JSON.
#pragma once

#include <string>
#include <vector>

#include "absl/status/status.h"
#include "core/character/character_model.h"

namespace aura {

// Writes PREFIX.skin.obj, PREFIX.aura.node, PREFIX.aura.ele, PREFIX.skeleton.json and returns
// the paths written in `written`.
absl::Status ExportCharacter(const CharacterModel& model, const std::string& prefix,
                             std::vector<std::string>* written);

}  // namespace aura
