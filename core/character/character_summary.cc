#include "core/character/character_summary.h"

#include "core/aura/skin_face_tets.h"
#include "core/geometry/mesh_topology.h"

namespace aura {

CharacterSummary Summarize(const CharacterModel& m) {
  CharacterSummary s;
  s.name = m.body.name;
  s.family = m.family;
  s.height_m = m.body.height_m;
  s.mass_kg = m.body.mass_kg;
  s.skin_vertices = static_cast<int>(m.body.skin.V.rows());
  s.skin_triangles = static_cast<int>(m.body.skin.F.rows());
  s.aura_vertices = m.aura.NumVertices();
  s.aura_tetrahedra = m.aura.NumTets();
  s.aura_pruned_tetrahedra = m.aura.pruned_tets;
  if (m.aura.pruned_tets > 0) {
    for (const SkinFaceTet& f : SkinFaceTets(m.aura, m.body.skin))
      s.skin_triangles_without_tet += f.tet < 0;
  }
  s.min_signed_tet_volume_m3 = MeasureTetMesh(m.aura.V, m.aura.T).min_signed_volume_m3;
  const bool skin_closed = AnalyzeTopology(m.body.skin).closed_manifold();
  const bool outer_closed = AnalyzeTopology(TriMesh{m.aura.V, m.aura.outer_faces}).closed_manifold();
  s.watertight = skin_closed && outer_closed && ValidateAuraMesh(m.aura, m.body.skin, 0).empty();
  s.build_seconds = m.build_seconds;
  return s;
}

nlohmann::json ToJson(const CharacterSummary& s) {
  return {
      {"name", s.name},
      {"family", s.family},
      {"height_m", s.height_m},
      {"mass_kg", s.mass_kg},
      {"skin_vertices", s.skin_vertices},
      {"skin_triangles", s.skin_triangles},
      {"aura_vertices", s.aura_vertices},
      {"aura_tetrahedra", s.aura_tetrahedra},
      {"aura_pruned_tetrahedra", s.aura_pruned_tetrahedra},
      {"skin_triangles_without_tet", s.skin_triangles_without_tet},
      {"min_signed_tet_volume_m3", s.min_signed_tet_volume_m3},
      {"watertight", s.watertight},
      {"build_seconds", s.build_seconds},
  };
}

}  // namespace aura
