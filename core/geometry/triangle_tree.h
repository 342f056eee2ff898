// Distance, inside/outside and winding-number queries against a triangle mesh, accelerated by
// an AABB tree: signed distances for the offset surface (paper section 4), and point
// location against the skin.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <vector>

#include "core/common/types.h"
#include "core/geometry/aabb_tree.h"

namespace aura {

struct ClosestPointResult {
  double distance = 0.0;     // |p - point|, metres
  Eigen::Vector3d point;     // closest point on the mesh, same frame as the query
  int face = -1;             // face containing it (one of them, on a shared edge or vertex)
  Eigen::Vector3d barycentric;  // point = sum_k barycentric[k] * V.row(F(face, k))
};

// Model in the Pinocchio sense: built once from a mesh (copied), then only read, so any
// number of threads may query one tree concurrently. Queries allocate nothing (they walk the
// tree with a fixed-size stack). Refit is the one mutation and must not overlap queries.
class TriangleTree {
 public:
  static constexpr double kNoBound = std::numeric_limits<double>::infinity();

  // mesh: #V x 3 metres (any frame; queries use the same frame), #F x 3 faces. Needs at
  // least one face. SignedDistance additionally needs a closed, consistently and outward
  // oriented 2-manifold (AnalyzeTopology(mesh).closed_manifold() and EnclosedVolume > 0).
  explicit TriangleTree(const TriMesh& mesh);

  // Exact closest point on the mesh surface to p (ties broken arbitrarily). upper_bound
  // (metres) is an optional distance known to be >= the true one, e.g. |p - q| for a surface
  // point q found by a neighbouring query; it only prunes the search (coherent grid queries
  // get much faster) and never changes the answer. If upper_bound is below the true distance
  // the result is "farther than the bound": face == -1 and distance == +infinity (point and
  // barycentric unset), found quickly since the bound prunes nearly the whole tree.
  ClosestPointResult ClosestPoint(const Eigen::Vector3d& p,
                                  double upper_bound = kNoBound) const;

  // Distance to the surface, negative inside. The sign is that of dot(p - closest,
  // pseudo-normal of the closest feature), with angle-weighted vertex normals, edge normals
  // the sum of the two face normals, and face normals (Baerentzen & Aanaes 2005); it is
  // exact for a closed manifold and costs nothing beyond the closest-point query, unlike the
  // winding number. Meaningless on open or inconsistently oriented meshes (use
  // WindingNumber there).
  double SignedDistance(const Eigen::Vector3d& p, double upper_bound = kNoBound) const;
  // The same, also returning the closest point (for callers that reuse it as a bound).
  // upper_bound must not be below the true distance (asserted); use SignedDistanceWithin
  // when it may be.
  double SignedDistance(const Eigen::Vector3d& p, double upper_bound,
                        ClosestPointResult* closest) const;

  // SignedDistance for a posed skin, which linear blend skinning can fold through itself (a
  // bent, twisted waist): there the closest feature's pseudo-normal points the wrong way and
  // calls points centimetres outside "inside". An inside verdict deeper than
  // kConfirmInsideDepthM is therefore confirmed with WindingNumber (O(#F), so only for those)
  // and flipped where that says outside; shallower ones keep the pseudo-normal's answer, so
  // touching stays touching and the test errs toward penetration.
  static constexpr double kConfirmInsideDepthM = 0.002;
  double SignedDistanceOfPosedSkin(const Eigen::Vector3d& p, double upper_bound,
                                   ClosestPointResult* closest) const;

  // Bounded query: true, with *signed_distance as SignedDistance would return it, if the
  // distance from p to the surface is <= bound (metres); false ("farther than bound",
  // *signed_distance untouched, closest->face == -1) otherwise. Cheap when false: the bound
  // prunes the tree. closest may be null.
  bool SignedDistanceWithin(const Eigen::Vector3d& p, double bound, double* signed_distance,
                            ClosestPointResult* closest = nullptr) const;

  // Generalized winding number (Jacobson et al. 2013): sum over faces of the signed solid
  // angle they subtend at p, over 4 pi. For a closed outward mesh it is 1 inside, 0 outside
  // (2 inside a doubly covered region); for open meshes it varies smoothly and
  // WindingNumber > 0.5 is the robust inside test. Exact sum over all faces: O(#F) per query,
  // meant for occasional point classification, not for dense grids.
  double WindingNumber(const Eigen::Vector3d& p) const;

  // Moves the vertices (same count, same faces) and updates every box without rebuilding the
  // tree topology; allocation-free. Query speed degrades if the mesh deforms far from the
  // shape the tree was built on; rebuild then. Pseudo-normals are not stored: a signed query
  // computes the one it needs from the current vertices (see SignedDistance), so a refit costs
  // only the face boxes and the node sweep.
  void Refit(const Vertices& V);

  const TriMesh& mesh() const { return mesh_; }
  // Unit normal of face f at the current (refitted) vertices, zero if degenerate; outward for
  // outward meshes.
  Eigen::Vector3d FaceNormal(int f) const;

 private:
  // Returns the closest feature: 0-2 a vertex (corner index), 3-5 the edge starting at corner
  // (feature - 3), 6 the face interior.
  int Closest(const Eigen::Vector3d& p, double upper_bound, ClosestPointResult* out) const;
  Eigen::AlignedBox3d FaceBox(int f) const;
  // Angle-weighted pseudo-normal of vertex v, not normalized: sum over its faces, in
  // increasing face order, of corner angle * unit face normal.
  Eigen::Vector3d VertexNormal(int v) const;

  TriMesh mesh_;
  AabbTree tree_;
  // Face f's neighbour across edge (F(f,k), F(f,k+1)), or -1 on a boundary.
  std::vector<int> edge_neighbor_;
  // Faces around each vertex, ascending (CSR): vertex v's are
  // vertex_faces_[vertex_face_begin_[v] .. vertex_face_begin_[v + 1]), as 3 * face + corner.
  std::vector<int> vertex_face_begin_;
  std::vector<int> vertex_faces_;
};

}  // namespace aura
