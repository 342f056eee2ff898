#include "core/collision/collision_model.h"

#include <algorithm>
#include <cassert>
#include <cstdint>
#include <unordered_map>

namespace aura {
namespace {

// Tets per leaf of a part's tree. A posed refit costs per node and a query per tet of every
// leaf it reaches (no per-tet box, RefitFromLeaves): 8 halves the nodes of 4 and, measured
// against the IK time of the same hug runs, lowers skinning + narrow phase from 1.17 to 1.03
// of it; 16 gains nothing more.
constexpr int kPartTreeLeafSize = 8;

}  // namespace

std::vector<int> PoissonDiskSubset(const Vertices& V, const std::vector<int>& candidates,
                                   double spacing_m) {
  if (!(spacing_m > 0)) return candidates;
  // Kept vertices bucketed by cells of side spacing_m: a conflict is in the 27 cells around.
  const auto cell_of = [&](int v) {
    return (V.row(v) / spacing_m).array().floor().cast<int64_t>().eval();
  };
  const auto key = [](int64_t x, int64_t y, int64_t z) {
    return ((x & 0x1FFFFF) << 42) | ((y & 0x1FFFFF) << 21) | (z & 0x1FFFFF);
  };
  std::unordered_map<int64_t, std::vector<int>> kept_in_cell;
  std::vector<int> out;
  const double spacing_sq = spacing_m * spacing_m;
  for (int v : candidates) {
    const auto c = cell_of(v);
    bool conflict = false;
    for (int dx = -1; dx <= 1 && !conflict; ++dx) {
      for (int dy = -1; dy <= 1 && !conflict; ++dy) {
        for (int dz = -1; dz <= 1 && !conflict; ++dz) {
          const auto it = kept_in_cell.find(key(c[0] + dx, c[1] + dy, c[2] + dz));
          if (it == kept_in_cell.end()) continue;
          for (int u : it->second) {
            if ((V.row(u) - V.row(v)).squaredNorm() < spacing_sq) {
              conflict = true;
              break;
            }
          }
        }
      }
    }
    if (conflict) continue;
    kept_in_cell[key(c[0], c[1], c[2])].push_back(v);
    out.push_back(v);
  }
  return out;
}

namespace {

QueryVerticesPtr ChooseQueryVertices(const AuraMesh& aura,
                                     const std::array<CollisionPart, kNumBodyParts>& parts,
                                     const QuerySpacing& spacing) {
  auto out = std::make_shared<QueryVertices>();
  out->spacing = spacing;
  for (int p = 0; p < kNumBodyParts; ++p) {
    const bool hand = p == kPartLeftHand || p == kPartRightHand;
    out->parts[p] =
        PoissonDiskSubset(aura.V, parts[p].skin_vertices, hand ? spacing.hand_m : spacing.body_m);
  }
  return out;
}

}  // namespace

QueryVerticesPtr QueryVerticesFor(const CharacterModel& model, const CollisionModel& collision,
                                  const QuerySpacing& spacing) {
  if (collision.query_vertices && collision.query_vertices->spacing == spacing) {
    return collision.query_vertices;
  }
  return ChooseQueryVertices(model.aura, collision.parts, spacing);
}

CollisionModelPtr BuildCollisionModel(const CharacterModel& model, const QuerySpacing& spacing) {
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
  out->tet_neighbors = ComputeTetNeighbors(aura.T);
  out->rest_skin_tree = std::make_shared<const TriangleTree>(model.body.skin);
  out->skin_face_tets = SkinFaceTets(aura, model.body.skin);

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
  for (CollisionPart& part : out->parts) {
    for (int t : part.tets) {
      for (int k = 0; k < 4; ++k) part.aura_vertices.push_back(aura.T(t, k));
    }
    std::sort(part.aura_vertices.begin(), part.aura_vertices.end());
    part.aura_vertices.erase(std::unique(part.aura_vertices.begin(), part.aura_vertices.end()),
                             part.aura_vertices.end());
  }
  out->query_vertices = ChooseQueryVertices(aura, out->parts, spacing);

  std::vector<Eigen::AlignedBox3d> boxes;
  for (CollisionPart& part : out->parts) {
    boxes.clear();
    for (int t : part.tets) {
      Eigen::AlignedBox3d box;
      for (int k = 0; k < 4; ++k) box.extend(aura.V.row(aura.T(t, k)).transpose());
      boxes.push_back(box);
    }
    part.rest_tree = AabbTree(boxes, kPartTreeLeafSize);
    const std::vector<AabbTree::Node>& nodes = part.rest_tree.nodes();
    part.leaf_vertex_offsets.assign(1, 0);
    for (const AabbTree::Node& node : nodes) {
      const size_t first = part.leaf_vertices.size();
      for (int i = node.begin; node.is_leaf() && i < node.begin + node.count; ++i)
        for (int k = 0; k < 4; ++k)
          part.leaf_vertices.push_back(aura.T(part.tets[part.rest_tree.items()[i]], k));
      std::sort(part.leaf_vertices.begin() + first, part.leaf_vertices.end());
      part.leaf_vertices.erase(std::unique(part.leaf_vertices.begin() + first, part.leaf_vertices.end()),
                               part.leaf_vertices.end());
      part.leaf_vertex_offsets.push_back(static_cast<int>(part.leaf_vertices.size()));
    }
    // Posed copies refit from leaf_vertices and are queried leaf-wise: the per-tet boxes
    // would only be copied into every workspace.
    part.rest_tree.DropItemBoxes();
    out->max_part_tets = std::max(out->max_part_tets, static_cast<int>(part.tets.size()));
  }
  return out;
}

}  // namespace aura
