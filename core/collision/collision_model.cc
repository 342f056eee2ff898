#include "core/collision/collision_model.h"

#include <algorithm>
#include <cassert>

namespace aura {

CollisionModelPtr BuildCollisionModel(const CharacterModel& model) {
  const AuraMesh& aura = model.aura;
  assert(aura.num_skin_vertices > 0 && aura.num_skin_vertices <= aura.NumVertices());
  assert(static_cast<int>(aura.vertex_part.size()) == aura.NumVertices() &&
         "BuildCollisionModel: aura.vertex_part not filled");
  assert(static_cast<int>(aura.tet_part.size()) == aura.NumTets() &&
         "BuildCollisionModel: aura.tet_part not filled");
  assert(aura.rest_signed_distance.size() == aura.NumVertices() &&
         "BuildCollisionModel: aura.rest_signed_distance not filled");

  auto out = std::make_shared<CollisionModel>();
  out->num_aura_vertices = aura.NumVertices();
  out->num_skin_vertices = aura.num_skin_vertices;
  out->num_tets = aura.NumTets();

  for (int t = 0; t < aura.NumTets(); ++t) {
    CollisionPart& part = out->parts[aura.tet_part[t]];
    part.tets.push_back(t);
    for (int k = 0; k < 4; ++k) {
      part.max_signed_distance_m =
          std::max(part.max_signed_distance_m, aura.rest_signed_distance[aura.T(t, k)]);
    }
  }
  for (int v = 0; v < aura.num_skin_vertices; ++v) {
    out->parts[aura.vertex_part[v]].skin_vertices.push_back(v);
  }

  std::vector<Eigen::AlignedBox3d> boxes;
  for (CollisionPart& part : out->parts) {
    boxes.clear();
    for (int t : part.tets) {
      Eigen::AlignedBox3d box;
      for (int k = 0; k < 4; ++k) box.extend(aura.V.row(aura.T(t, k)).transpose());
      boxes.push_back(box);
    }
    part.rest_tree = AabbTree(boxes);
    out->max_part_tets = std::max(out->max_part_tets, static_cast<int>(part.tets.size()));
  }
  return out;
}

}  // namespace aura
