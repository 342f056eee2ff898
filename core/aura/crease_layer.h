// Keeping every tet of the template aura movable by the ARAP fit (arap_fit.h), which pins all
// skin vertices: a tet whose four vertices are all skin vertices ("all-skin" tet) has a shape
// fixed by the character's skin, and in creases (armpit, crotch, between the fingers) where
// TetGen bridges the gap between two skin sheets with such tets, a character whose crease
// closes a little more than the template's inverts them, and nothing the fit does can help.
// Splitting such a tet by an interior point does not help either: the children's volumes sum
// to the parent's, whatever the point. What helps is connectivity in which no four skin
// vertices bound a tet, so the tools here:
//   1. CreaseLayerPoints: a layer of interior points just off the skin in the creases, given
//      to TetGen (-i) so that it connects each crease sheet to free points, not to the other
//      sheet;
//   2. FlipOutAllSkinTets: for the few all-skin tets TetGen still makes, 2-3 flips with a
//      neighbour that has a free apex (the three new tets all hold that free vertex);
//   3. StarInsertIntoAllSkinTets: for any still left (typically a wedge filling a concave
//      fold of the skin, two skin faces, too close to the skin for TetGen to take a point),
//      a new free vertex whose star replaces the tet and its neighbours.
// A weaker form of the same trap: a free vertex whose tets also hold skin vertices of both
// sheets of a crease (a "chord", an edge between two skin vertices that is no skin edge) must
// lie on the right side of planes through both sheets at once; a character whose sheets slide
// along each other (the toes of two real meshes) can leave no such place. SplitSkinChords
// removes every chord, so that the skin vertices of any tet lie on one skin face.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/common/types.h"
#include "core/geometry/triangle_tree.h"

namespace aura {

// Indices of the tets of T whose four vertices are all < num_skin_vertices.
std::vector<int> AllSkinTets(const Tetrahedra& T, int num_skin_vertices);

struct CreaseLayerOptions {
  // Height h of the point above skin vertex v (along its outward normal): the smaller of
  // gap_fraction x the gap across the crease (the normal ray's distance to the skin beyond)
  // and edge_fraction x the mean length of v's skin edges. 0.4 of the gap keeps the points
  // of the two sheets of a crease apart (0.2 gap) and off the middle; half an edge length
  // gives tets to v's one-ring with dihedral angles near TetGen's own.
  double gap_fraction = 0.4;
  double edge_fraction = 0.5;
  // A point is kept only if its distance to the skin is at least this fraction of h (the
  // normal may point into a nearby sheet at a saddle) ...
  double clearance_fraction = 0.5;
  // ... and no kept point is closer to another than this fraction of the smaller of their
  // vertices' mean edge lengths. One point per vertex (fraction < 1) cuts the all-skin tets
  // of the built-in body 1533 -> ~40 but adds ~10k tets (41k in all); 1.5 (about one point
  // per vertex and its ring) leaves ~150 for the later rounds and adds ~3k.
  double merge_fraction = 1.5;
  // Rays are traced this far; a vertex with no skin within it has no crease gap.
  double max_gap_m = 0.15;
};

// skin: the closed outward skin (metres) and `tree` built on it; vertices: skin vertex
// indices needing a free neighbour. Returns the layer points (metres, skin frame), strictly
// outside the skin, deterministic for given inputs.
std::vector<Eigen::Vector3d> CreaseLayerPoints(const TriMesh& skin, const TriangleTree& tree,
                                               const std::vector<int>& vertices,
                                               const CreaseLayerOptions& options = {});

// Distance along the ray x + s n (n unit, s > 0) to where it first enters the skin again,
// by sphere tracing the signed distance; +infinity if not within max_s (metres).
double RayGapToSkin(const TriangleTree& tree, const Eigen::Vector3d& x, const Eigen::Vector3d& n,
                    double max_s);

struct FlipReport {
  int flips = 0;      // 2-3 flips done
  int remaining = 0;  // all-skin tets no flip could remove
};

// Removes all-skin tets by 2-3 flips: tets K = (a,b,c,d) and N = (a,b,c,e) sharing an
// interior face, e a free vertex (>= num_skin_vertices), are replaced by the three tets
// around the edge d-e when that edge crosses triangle abc (all three positive) and each new
// tet's volume exceeds min_volume_m3 and min dihedral exceeds min_dihedral_deg. The boundary
// (skin and outer faces) is unchanged, no vertex is added or moved. T: positive tets,
// modified in place (#T grows by one per flip).
FlipReport FlipOutAllSkinTets(const Vertices& V, int num_skin_vertices, double min_volume_m3,
                              double min_dihedral_deg, Tetrahedra* T);

// For each all-skin tet K that is left: a new free vertex p in the cavity made of K and its
// neighbours across its interior faces, the cavity re-meshed as the star of p (one tet per
// cavity boundary face). p is the candidate (on segments from K's centroid toward the
// cavity's other vertices) whose star tets have the largest minimum dihedral angle, all above
// min_dihedral_deg and min_volume_m3; K's four skin vertices then no longer bound a tet. The
// boundary is unchanged; V gains one row per insertion. Returns the all-skin tets left.
int StarInsertIntoAllSkinTets(int num_skin_vertices, double min_volume_m3,
                              double min_dihedral_deg, Vertices* V, Tetrahedra* T,
                              int* inserted = nullptr);

// Splits every chord of T (an edge joining two skin vertices, < num_skin_vertices, that is not
// an edge of skin.F) at its midpoint: each tet around it is halved, the midpoint becomes a new
// free vertex (appended to V). Positive tets stay positive, the boundary is unchanged, and no
// chord is made (every new edge ends at a new vertex). Returns the number of chords split.
int SplitSkinChords(const Triangles& skin_faces, int num_skin_vertices, Vertices* V, Tetrahedra* T);

}  // namespace aura
