// A character's closed skin in its current pose, with the AABB tree that the penetration and
// contact measurements query, and the per-vertex signed distances of one skin to another.
//
// Why refit and not rebuild: every character keeps its skin topology for the whole run, so the
// tree is built once (edge adjacency sort, median-split build, allocations) and each frame only
// moves the vertices: TriangleTree::Refit recomputes face boxes, normals and node boxes in one
// linear, allocation-free pass. metrics_test's SkinPairSpeed prints both costs: on a
// 7,002-vertex, 14,000-face skin refit takes ~1.2 ms of CPU and a rebuild ~6.2 ms (5x), because
// the build sorts 42,000 half-edges and median-splits the boxes (O(F log F), allocating) while
// refit touches each face once. Refit boxes are looser after large articulation (an arm raised
// overhead), which slows queries somewhat but never changes an answer.
//
// Refit is still the largest per-frame cost, so it is lazy: Update only copies the vertices
// and their bounding box, and the tree is refitted when some partner vertex comes within the
// margin of that box (frames where the characters are apart refit nothing).
#pragma once

#include <Eigen/Geometry>
#include <limits>
#include <vector>

#include "core/common/types.h"
#include "core/geometry/triangle_tree.h"

namespace aura::metrics {

// Model + per-frame state of one skin, owned by one stream. Update and RefitTree must not
// overlap queries.
class PosedSkin {
 public:
  // rest_skin: the character's skin (metres, any frame), a closed, outward-oriented
  // 2-manifold (asserted): signed distances need that. The faces are kept; vertices are
  // replaced by every Update.
  explicit PosedSkin(const TriMesh& rest_skin);

  // posed: #V x 3 world positions (metres), same vertex count and order as the rest skin.
  // Copies them and their bounding box and marks the tree stale; allocation-free.
  void Update(const Vertices& posed);
  // Refits the tree to the last Update's vertices if it is stale; allocation-free.
  void RefitTree();

  const Vertices& vertices() const { return posed_; }
  int num_vertices() const { return static_cast<int>(posed_.rows()); }
  // The tree over the current vertices: RefitTree must have run since the last Update.
  const TriangleTree& tree() const;
  bool tree_stale() const { return stale_; }
  // World-frame bounding box of the posed vertices (the skin lies inside it).
  const Eigen::AlignedBox3d& box() const { return box_; }
  // Whether any of `points` lies within `margin` (metres) of box(): only then can one of them
  // be inside the skin or within margin of it.
  bool AnyWithin(const Vertices& points, double margin) const;

 private:
  TriangleTree tree_;
  Vertices posed_;
  Eigen::AlignedBox3d box_;
  bool stale_ = false;
};

// Distances beyond the margin are stored as this: "farther than margin, and outside".
inline constexpr double kFar = std::numeric_limits<double>::infinity();

// Signed distances (metres, negative inside the partner) of every vertex of one skin to the
// other skin, in both directions, for one frame.
struct PairDistances {
  // Negative (inside) distances are always exact, positive ones up to `margin`; the rest
  // are kFar. A vertex farther than `margin`
  // from the partner's bounding box is certainly outside and farther than margin, so it costs
  // one box test and no tree query: the prefilter that makes most vertices free.
  double margin = 0.0;
  std::vector<double> a_to_b;  // #V_a: vertex i of A against B's closed skin
  std::vector<double> b_to_a;  // #V_b: vertex i of B against A's closed skin
};

// Fills out->a_to_b and out->b_to_a (resized only when the vertex count changes, so a reused
// PairDistances is allocation-free). Refits a's and b's trees where needed (both at once, with
// oneTBB), then runs both directions, parallel over vertices; within a block each query is
// bounded by the distance to the previous vertex's closest point (vertices with nearby indices
// are nearby on a skin), which prunes part of the tree walk.
void ComputePairDistances(PosedSkin* a, PosedSkin* b, double margin, PairDistances* out);

// One direction of the above: out[i] = signed distance of points.row(i) to `partner`, or kFar
// beyond the margin. out is resized to #points. partner's tree must be fresh unless no point
// is within margin of its box (asserted).
void SignedDistancesNear(const Vertices& points, const PosedSkin& partner, double margin,
                         std::vector<double>* out);

}  // namespace aura::metrics
