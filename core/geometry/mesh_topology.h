// Topology and integral checks of a triangle mesh: is it a closed, consistently oriented
// 2-manifold (what TetGen and the winding-number/pseudo-normal signs need), how many pieces,
// what volume. Used to validate skins, extracted offset surfaces and remesher output.
#pragma once

#include <string>
#include <vector>

#include "core/common/types.h"

namespace aura {

// Counts over the undirected edges {u, v} of the faces and the vertices the faces reference
// (vertices no face uses are ignored everywhere below).
struct MeshTopologyReport {
  int boundary_edges = 0;      // edges used by exactly 1 face
  int nonmanifold_edges = 0;   // edges used by 3 or more faces
  int inconsistent_edges = 0;  // edges used by 2 faces that traverse it in the same direction
  int components = 0;          // connected components of faces (joined through shared vertices)
  int euler_characteristic = 0;  // V - E + F over referenced vertices; 2 per closed sphere
  // Vertices whose incident faces do not form one edge-connected fan (two cones touching at a
  // tip, say). Such a mesh can pass every edge test and still not be a manifold.
  int nonmanifold_vertices = 0;
  int degenerate_faces = 0;  // faces that repeat a vertex index

  // True for a watertight, consistently oriented 2-manifold (every edge has exactly two faces,
  // traversed in opposite directions, and every vertex is a single fan). It says nothing
  // about orientation being outward (check EnclosedVolume > 0) or self-intersection.
  bool closed_manifold() const {
    return boundary_edges == 0 && nonmanifold_edges == 0 && inconsistent_edges == 0 &&
           nonmanifold_vertices == 0 && degenerate_faces == 0;
  }
  // One line for logs and test failures, e.g. "closed manifold, 1 component, chi=2".
  std::string Describe() const;
};

MeshTopologyReport AnalyzeTopology(const TriMesh& mesh);

// Volume enclosed by the mesh (cubic metres) by the divergence theorem: sum over faces of
// dot(a, cross(b, c)) / 6. Positive for a closed mesh with outward (counter-clockwise from
// outside) faces, negative if all faces are flipped; meaningless for an open mesh. Computed
// relative to the mesh's first vertex so that a mesh far from the origin loses no precision.
double EnclosedVolume(const TriMesh& mesh);

// Sum of triangle areas, square metres.
double SurfaceArea(const TriMesh& mesh);

// The boundary edges chained into closed vertex loops. Each loop lists vertex indices in the
// direction the adjacent faces traverse their boundary edges (so a face that closes the hole
// must use the loop reversed). Where several boundary loops touch at one vertex, the split
// into loops at that vertex is arbitrary but every boundary edge is in exactly one loop.
// Edges used by 3 or more faces are not boundary edges and are ignored.
std::vector<std::vector<int>> BoundaryLoops(const TriMesh& mesh);

}  // namespace aura
