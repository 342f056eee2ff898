// Per-character collision data derived once from a CharacterModel (paper section 5.1): which
// tets and skin vertices belong to each of the 16 body parts, the AABB-tree topology of each
// part's tets, and each part's largest rest signed distance (SD_max of paper eq. 10).
//
// This is model data in the Pinocchio sense: built at load, never changed, shared by every
// stream through shared_ptr<const>. Each stream copies the trees into its PosedCharacter once
// and only refits them per frame (posed_character.h); the tet neighbours serve the narrow
// phase's walks (narrow_phase.h). It lives beside CharacterModel rather than inside it
// because only the collision area needs it.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "core/aura/body_parts.h"
#include "core/aura/skin_face_tets.h"
#include "core/character/character_model.h"
#include "core/geometry/aabb_tree.h"
#include "core/geometry/tet_adjacency.h"
#include "core/geometry/triangle_tree.h"

namespace aura {

struct CollisionPart {
  // Indices into aura.T of the tets whose tet_part is this part (the sub-mesh), increasing.
  std::vector<int> tets;
  // Skin vertex indices (rows [0, num_skin_vertices) of aura.V) whose vertex_part is this
  // part, increasing. These are what the part's inner cylinder bounds.
  std::vector<int> skin_vertices;
  // Every aura vertex of `tets` (rows of aura.V), increasing: what posing this part's
  // sub-mesh has to skin.
  std::vector<int> aura_vertices;
  // Tree over `tets` (item k = tets[k]) built on the rest pose, character frame, without its
  // per-tet boxes (AabbTree::DropItemBoxes). Only its topology matters at run time: posed
  // copies are refitted (cheaper than rebuilding, see RefitVersusRebuild in
  // tests/collision/posed_character_test.cc for the figures).
  AabbTree rest_tree;
  // Per node of rest_tree, the distinct aura vertices of a leaf's tets (none for an internal
  // node): leaf_vertices[leaf_vertex_offsets[n], leaf_vertex_offsets[n + 1]). A posed leaf's
  // box is theirs, each vertex read once rather than once per tet around it.
  std::vector<int> leaf_vertex_offsets;
  std::vector<int> leaf_vertices;
  // max rest_signed_distance over the vertices of `tets`, metres (SD_max of eq. 10); 0 for a
  // part without tets.
  double max_signed_distance_m = 0;
};

// Which skin vertices the frame path locates in the partner's aura: an evenly spread subset,
// no two chosen vertices closer than the spacing at rest (metres; greedy Poisson-disk in vertex
// order). The solve uses at most a few hundred points a frame
// (SessionOptions::max_ik_constraints) while a close embrace holds thousands, so querying all
// ~7k vertices mostly buys constraints that are dropped; 3 cm keeps about a third of the skin
// (every 6 cm^2 one point) and the narrow phase costs that much less. The hands are sampled
// finer: their contacts (a handshake, a hand on a shoulder) cover a few square centimetres,
// and the fingers are only 2 cm thick. 0: every vertex, as in the paper. A session chooses its
// spacing (SessionOptions::query_spacing); this is its default.
struct QuerySpacing {
  double body_m = 0.03;
  double hand_m = 0.015;  // the two hand parts
  bool operator==(const QuerySpacing&) const = default;
};

// The skin vertices located at one spacing: per body part, the subset of
// CollisionPart::skin_vertices kept by PoissonDiskSubset, increasing.
struct QueryVertices {
  QuerySpacing spacing;
  std::array<std::vector<int>, kNumBodyParts> parts;
};

using QueryVerticesPtr = std::shared_ptr<const QueryVertices>;

struct CollisionModel {
  std::array<CollisionPart, kNumBodyParts> parts;
  // Face neighbours of every aura tet (the whole mesh, across parts), for the narrow
  // phase's walk from a point's previous tet.
  TetNeighbors tet_neighbors;
  // The rest skin's triangle tree (posed copies are refitted: the penetration guard's inside
  // test) and, per skin face, the aura tet it bounds (skin_face_tets.h).
  std::shared_ptr<const TriangleTree> rest_skin_tree;
  std::vector<SkinFaceTet> skin_face_tets;
  int num_aura_vertices = 0;
  int num_skin_vertices = 0;
  int num_tets = 0;
  // Largest part tet count, so workspaces can size per-part buffers.
  int max_part_tets = 0;
  // The query vertices at the spacing the model was built with (by default QuerySpacing{}),
  // so that sessions at that spacing share them (QueryVerticesFor).
  QueryVerticesPtr query_vertices;
};

using CollisionModelPtr = std::shared_ptr<const CollisionModel>;

// Builds the part lists and rest trees of `model.aura` (V, T, num_skin_vertices,
// rest_signed_distance, vertex_part and tet_part must be filled; asserts otherwise) and the
// query vertices at `spacing`. Allocates; call once per character at load.
CollisionModelPtr BuildCollisionModel(const CharacterModel& model,
                                      const QuerySpacing& spacing = {});

// The query vertices of `model` (whose collision data is `collision`) at `spacing`: the
// collision model's own when its spacing matches (shared, nothing computed), else a new
// subset (allocates; call when a session opens).
QueryVerticesPtr QueryVerticesFor(const CharacterModel& model, const CollisionModel& collision,
                                  const QuerySpacing& spacing);

// The vertices of `candidates` (increasing) kept by a greedy Poisson-disk pass at
// `spacing_m` over their positions in V (rows): a vertex is kept unless an earlier kept one
// lies within spacing_m. spacing_m <= 0 keeps all. Increasing order.
std::vector<int> PoissonDiskSubset(const Vertices& V, const std::vector<int>& candidates,
                                   double spacing_m);

}  // namespace aura
