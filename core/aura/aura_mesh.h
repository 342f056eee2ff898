// The aura mesh (paper section 4): a tetrahedral mesh of the interaction space between a
// character's skin (inner boundary) and an offset surface a distance d outside it (outer
// boundary). Every character of a family has an aura with the same topology, so a point of
// the interaction space is named by (tet index, barycentric coordinates) in every character
// (paper eqs. 6-7).
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/common/types.h"
#include "core/skinning/skin_weights.h"

namespace aura {

struct AuraMesh {
  // #V x 3 rest positions, metres, character frame (the skin's frame). Rows
  // [0, num_skin_vertices) ARE the skin vertices, in skin order and bit-identical to them;
  // the rest are the outer-surface vertices followed by TetGen's interior Steiner points.
  Vertices V;
  // #T x 4 indices into V, positively oriented (dot(b-a, cross(c-a, d-a)) > 0).
  Tetrahedra T;
  // Number of skin vertices at the front of V. The inner boundary of T is exactly the skin:
  // the same vertices and the same triangles, with no Steiner point on it.
  int num_skin_vertices = 0;
  // #F_out x 3 indices into V of the outer boundary, counter-clockwise seen from outside
  // (away from the body). The inner boundary faces are the skin's own triangles.
  Triangles outer_faces;
  // #V distance of each vertex from the skin at rest, metres: 0 on the skin, about d on the
  // outer surface, never negative. Feeds the distance weights of paper eq. (10).
  Eigen::VectorXd rest_signed_distance;
  // One row per vertex of V: LBS weights (paper eq. 1). Rows of skin vertices equal the
  // skin's weights exactly; the others come from the biharmonic solve (aura_weights.h).
  SkinWeights weights;
  // #V body part (0..15, see body_parts.h) of each vertex: the part of its dominant joint.
  std::vector<uint8_t> vertex_part;
  // #T body part of each tet: the majority part of its four vertices (body_parts.h).
  std::vector<uint8_t> tet_part;
  // Tets a family build removed from the template where members' skins differ too much for one
  // connectivity (narrow gaps: between toes, lips; aura_prune.h). Where it is above 0, the
  // skin faces of those gaps bound no tet and the cavities' faces are boundary faces too.
  // 0 for the built-in cast.
  int pruned_tets = 0;

  int NumVertices() const { return static_cast<int>(V.rows()); }
  int NumTets() const { return static_cast<int>(T.rows()); }
};

// Shape figures of a tet mesh, for the build checks and the reports.
struct TetMeshQuality {
  double min_signed_volume_m3 = 0;
  double max_signed_volume_m3 = 0;
  double min_dihedral_deg = 0;
  double max_radius_edge_ratio = 0;
  int num_nonpositive = 0;  // tets with signed volume <= 0
};
TetMeshQuality MeasureTetMesh(const Vertices& V, const Tetrahedra& T);

// A triangle's vertex indices in increasing order: the key that identifies a face whatever its
// orientation (face maps of BoundaryFaces, the crease layer).
using FaceKey = std::array<int, 3>;
inline FaceKey SortedFaceKey(int a, int b, int c) {
  FaceKey k = {a, b, c};
  std::sort(k.begin(), k.end());
  return k;
}

// Faces of T that belong to exactly one tet, oriented outward from the tet region.
Triangles BoundaryFaces(const Tetrahedra& T);

// Checks the structural contract of an AuraMesh against the skin it was built on: skin rows
// identical, inner boundary == skin triangles, outer faces == the rest of the boundary,
// positive volumes above `min_volume_m3`, and per-vertex/per-tet array sizes (arrays that are
// still empty are not checked). A pruned aura (pruned_tets > 0) may leave skin faces out and
// have cavity faces on its boundary; its skin and outer faces must keep their orientation and
// every outer face must remain. Returns "" or the first violation found.
std::string ValidateAuraMesh(const AuraMesh& aura, const TriMesh& skin, double min_volume_m3);

}  // namespace aura
