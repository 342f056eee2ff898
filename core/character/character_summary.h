// The one-line-per-character facts `aura-build cast --json` and `aura-build inspect` print.
#pragma once

#include <nlohmann/json.hpp>

#include "core/character/character_model.h"

namespace aura {

struct CharacterSummary {
  std::string name;
  std::string family;
  double height_m = 0;
  double mass_kg = 0;
  int skin_vertices = 0;
  int skin_triangles = 0;
  int aura_vertices = 0;
  int aura_tetrahedra = 0;
  int aura_pruned_tetrahedra = 0;  // removed from narrow skin gaps (aura_prune.h)
  // Skin triangles that bound no aura tet: 0 unless the aura was pruned.
  int skin_triangles_without_tet = 0;
  double min_signed_tet_volume_m3 = 0;
  // The skin is a closed 2-manifold and the aura's boundary is exactly skin + a closed outer
  // surface, both consistently oriented (for a pruned aura: its skin and outer faces, plus the
  // faces of the pruned gaps; ValidateAuraMesh).
  bool watertight = false;
  double build_seconds = 0;
};

CharacterSummary Summarize(const CharacterModel& model);
nlohmann::json ToJson(const CharacterSummary& summary);

}  // namespace aura
