// Turning an exported render mesh into a closed skin: weld the vertices glTF splits at
// normal/UV seams, then close small holes (eye sockets, mouth, neck cuts). The caller checks
// the result with AnalyzeTopology (mesh_topology.h).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/common/types.h"

namespace aura {

struct WeldResult {
  TriMesh mesh;  // welded vertices in original order (first of each group); re-indexed
  // Welded index of each original vertex; -1 for a vertex no triangle uses (dropped).
  std::vector<int> welded_of_original;
  int vertices_merged = 0;       // original vertices that joined an earlier one
  int vertices_unused = 0;       // original vertices no triangle references
  int triangles_degenerate = 0;  // triangles dropped because welding made them repeat a vertex
};

// Merges vertices whose positions are bitwise identical (after -0 == +0) into the first of
// them and drops vertices no triangle uses. Only identical positions are merged, never near
// ones, so distinct skin points (lips closed at rest) stay apart.
WeldResult WeldVertices(const TriMesh& mesh);

// Averages the rows of `per_original` (#original x C) into #welded x C rows using the weld map;
// used for skin weights, which seam duplicates normally share exactly.
Eigen::MatrixXd WeldRows(const Eigen::MatrixXd& per_original, const WeldResult& weld);

struct HoleFillReport {
  int holes_closed = 0;
  int vertices_added = 0;
  int triangles_added = 0;
  std::vector<int> closed_loop_sizes;   // vertices per closed loop
  std::vector<int> skipped_loop_sizes;  // loops larger than the bound, left open
};

// Closes each boundary loop of at most `max_loop_vertices` vertices (BoundaryLoops order):
// a 3-loop by one triangle; a longer loop by a fan around one new vertex at the loop's
// centroid, whose row of `dense_weights` (#V x C, appended) is the loop vertices' mean, so
// the patch follows the rim when skinned. A planar hole closes with no change of volume beyond
// the hole itself; a strongly non-planar loop may make a patch that self-intersects (not
// checked here). New faces use the loop reversed, matching the rim's orientation.
HoleFillReport CloseHoles(int max_loop_vertices, TriMesh* mesh, Eigen::MatrixXd* dense_weights);

}  // namespace aura
