#include "core/geometry/triangle_tree.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

namespace aura {
namespace {

// Closest point on triangle (a, b, c) to p (Ericson, Real-Time Collision Detection 5.1.5).
// Sets the barycentric weights and returns the feature code (see TriangleTree::Closest);
// weights of vertices off the feature are exactly zero, which the sign test relies on.
int ClosestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                      const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                      Eigen::Vector3d* bary) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return *bary = {1, 0, 0}, 0;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return *bary = {0, 1, 0}, 1;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    return *bary = {1 - v, v, 0}, 3;  // edge a-b
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return *bary = {0, 0, 1}, 2;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    return *bary = {1 - w, 0, w}, 5;  // edge c-a
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return *bary = {0, 1 - w, w}, 4;  // edge b-c
  }
  const double denom = 1.0 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  return *bary = {1 - v - w, v, w}, 6;
}

std::uint64_t EdgeKey(int u, int v) {
  return (static_cast<std::uint64_t>(std::min(u, v)) << 32) |
         static_cast<std::uint64_t>(std::max(u, v));
}

}  // namespace

TriangleTree::TriangleTree(const TriMesh& mesh) : mesh_(mesh) {
  assert(mesh.F.rows() > 0 && "TriangleTree: the mesh has no faces");
  const int num_faces = static_cast<int>(mesh_.F.rows());
  // Edge neighbours by sorting half-edges on their undirected key; an edge with other than
  // two uses keeps -1 (the mesh is then not a closed manifold and signs are not promised).
  struct Use { std::uint64_t key; int face_edge; };
  std::vector<Use> uses;
  uses.reserve(static_cast<std::size_t>(num_faces) * 3);
  for (int f = 0; f < num_faces; ++f)
    for (int k = 0; k < 3; ++k) uses.push_back({EdgeKey(mesh_.F(f, k), mesh_.F(f, (k + 1) % 3)), 3 * f + k});
  std::sort(uses.begin(), uses.end(), [](const Use& a, const Use& b) { return a.key < b.key; });
  edge_neighbor_.assign(uses.size(), -1);
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while (j < uses.size() && uses[j].key == uses[i].key) ++j;
    if (j - i == 2) {
      edge_neighbor_[uses[i].face_edge] = uses[i + 1].face_edge / 3;
      edge_neighbor_[uses[i + 1].face_edge] = uses[i].face_edge / 3;
    }
    i = j;
  }
  vertex_face_begin_.assign(static_cast<std::size_t>(mesh_.V.rows()) + 1, 0);
  for (int f = 0; f < num_faces; ++f)
    for (int k = 0; k < 3; ++k) ++vertex_face_begin_[mesh_.F(f, k) + 1];
  for (std::size_t v = 1; v < vertex_face_begin_.size(); ++v) vertex_face_begin_[v] += vertex_face_begin_[v - 1];
  vertex_faces_.resize(static_cast<std::size_t>(num_faces) * 3);
  std::vector<int> fill(vertex_face_begin_.begin(), vertex_face_begin_.end() - 1);
  for (int f = 0; f < num_faces; ++f)
    for (int k = 0; k < 3; ++k) vertex_faces_[fill[mesh_.F(f, k)]++] = 3 * f + k;
  std::vector<Eigen::AlignedBox3d> boxes(static_cast<std::size_t>(num_faces));
  for (int f = 0; f < num_faces; ++f) boxes[f] = FaceBox(f);
  tree_ = AabbTree(boxes);
}

void TriangleTree::Refit(const Vertices& V) {
  assert(V.rows() == mesh_.V.rows() && "TriangleTree::Refit: vertex count changed");
  mesh_.V = V;  // same size: Eigen copies into the existing storage
  tree_.RefitInPlace([this](int f, Eigen::AlignedBox3d* box) { *box = FaceBox(f); });
}

Eigen::AlignedBox3d TriangleTree::FaceBox(int f) const {
  const double* a = mesh_.V.row(mesh_.F(f, 0)).data();
  const double* b = mesh_.V.row(mesh_.F(f, 1)).data();
  const double* c = mesh_.V.row(mesh_.F(f, 2)).data();
  Eigen::AlignedBox3d box;
  for (int d = 0; d < 3; ++d) {
    box.min()[d] = std::min(a[d], std::min(b[d], c[d]));
    box.max()[d] = std::max(a[d], std::max(b[d], c[d]));
  }
  return box;
}

Eigen::Vector3d TriangleTree::FaceNormal(int f) const {
  const Eigen::Vector3d x0 = mesh_.V.row(mesh_.F(f, 0)).transpose();
  const Eigen::Vector3d x1 = mesh_.V.row(mesh_.F(f, 1)).transpose();
  const Eigen::Vector3d x2 = mesh_.V.row(mesh_.F(f, 2)).transpose();
  const Eigen::Vector3d n = (x1 - x0).cross(x2 - x0);
  const double len = n.norm();
  return len > 0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::Zero();
}

Eigen::Vector3d TriangleTree::VertexNormal(int v) const {
  // Only queries whose closest feature is a vertex need this (a minority), so it is computed
  // here from the one-ring rather than for every vertex at every refit; summed in the same
  // order as a per-refit accumulation over faces would, so the value is the same.
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  for (int i = vertex_face_begin_[v]; i < vertex_face_begin_[v + 1]; ++i) {
    const int f = vertex_faces_[i] / 3, k = vertex_faces_[i] % 3;
    const Eigen::Vector3d x = mesh_.V.row(mesh_.F(f, k)).transpose();
    const Eigen::Vector3d e1 = mesh_.V.row(mesh_.F(f, (k + 1) % 3)).transpose() - x;
    const Eigen::Vector3d e2 = mesh_.V.row(mesh_.F(f, (k + 2) % 3)).transpose() - x;
    const double angle = std::atan2(e1.cross(e2).norm(), e1.dot(e2));
    normal += angle * FaceNormal(f);
  }
  return normal;
}

int TriangleTree::Closest(const Eigen::Vector3d& p, double upper_bound,
                          ClosestPointResult* out) const {
  const auto& nodes = tree_.nodes();
  const auto& items = tree_.items();
  double best2 = upper_bound * upper_bound;
  int best_feature = -1;
  int stack[AabbTree::kMaxStack];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const AabbTree::Node& node = nodes[stack[--top]];
    if (node.box.squaredExteriorDistance(p) > best2) continue;
    if (node.is_leaf()) {
      for (int i = node.begin; i < node.begin + node.count; ++i) {
        const int f = items[i];
        Eigen::Vector3d bary;
        const Eigen::Vector3d a = mesh_.V.row(mesh_.F(f, 0)).transpose();
        const Eigen::Vector3d b = mesh_.V.row(mesh_.F(f, 1)).transpose();
        const Eigen::Vector3d c = mesh_.V.row(mesh_.F(f, 2)).transpose();
        const int feature = ClosestOnTriangle(p, a, b, c, &bary);
        const Eigen::Vector3d q = bary[0] * a + bary[1] * b + bary[2] * c;
        const double d2 = (q - p).squaredNorm();
        // "<=" for the first candidate so that a bound equal to the true distance still
        // yields a result.
        if (d2 < best2 || (best_feature < 0 && d2 <= best2)) {
          best2 = d2;
          best_feature = feature;
          out->point = q;
          out->face = f;
          out->barycentric = bary;
        }
      }
    } else {
      // Visit the nearer child first (pushed last) so the bound shrinks early.
      const double dl = nodes[node.left].box.squaredExteriorDistance(p);
      const double dr = nodes[node.right].box.squaredExteriorDistance(p);
      stack[top++] = dl < dr ? node.right : node.left;
      stack[top++] = dl < dr ? node.left : node.right;
    }
  }
  if (best_feature < 0) {  // nothing within upper_bound
    out->face = -1;
    out->distance = std::numeric_limits<double>::infinity();
    return -1;
  }
  out->distance = std::sqrt(best2);
  return best_feature;
}

ClosestPointResult TriangleTree::ClosestPoint(const Eigen::Vector3d& p, double upper_bound) const {
  ClosestPointResult result;
  Closest(p, upper_bound, &result);
  return result;
}

double TriangleTree::SignedDistance(const Eigen::Vector3d& p, double upper_bound) const {
  ClosestPointResult closest;
  return SignedDistance(p, upper_bound, &closest);
}

double TriangleTree::SignedDistance(const Eigen::Vector3d& p, double upper_bound,
                                    ClosestPointResult* closest) const {
  double d = 0.0;
  const bool found = SignedDistanceWithin(p, upper_bound, &d, closest);
  assert(found && "TriangleTree: upper_bound below the true distance");
  (void)found;
  return d;
}

double TriangleTree::SignedDistanceOfPosedSkin(const Eigen::Vector3d& p, double upper_bound,
                                               ClosestPointResult* closest) const {
  const double d = SignedDistance(p, upper_bound, closest);
  return d < -kConfirmInsideDepthM && WindingNumber(p) < 0.5 ? -d : d;
}

bool TriangleTree::SignedDistanceWithin(const Eigen::Vector3d& p, double bound,
                                        double* signed_distance,
                                        ClosestPointResult* closest) const {
  ClosestPointResult local;
  ClosestPointResult* out = closest != nullptr ? closest : &local;
  const int feature = Closest(p, bound, out);
  if (feature < 0) return false;
  const int f = out->face;
  Eigen::Vector3d normal;
  if (feature < 3) {
    normal = VertexNormal(mesh_.F(f, feature));
  } else if (feature < 6) {
    const int neighbor = edge_neighbor_[3 * f + (feature - 3)];
    normal = FaceNormal(f) + (neighbor >= 0 ? FaceNormal(neighbor) : Eigen::Vector3d::Zero());
  } else {
    normal = FaceNormal(f);
  }
  const double side = (p - out->point).dot(normal);
  *signed_distance = side < 0 ? -out->distance : out->distance;
  return true;
}

double TriangleTree::WindingNumber(const Eigen::Vector3d& p) const {
  // Signed solid angle of each triangle (Van Oosterom & Strackee 1983):
  // tan(omega / 2) = det[a b c] / (|a||b||c| + (a.b)|c| + (a.c)|b| + (b.c)|a|).
  double total = 0.0;
  for (Eigen::Index f = 0; f < mesh_.F.rows(); ++f) {
    const Eigen::Vector3d a = mesh_.V.row(mesh_.F(f, 0)).transpose() - p;
    const Eigen::Vector3d b = mesh_.V.row(mesh_.F(f, 1)).transpose() - p;
    const Eigen::Vector3d c = mesh_.V.row(mesh_.F(f, 2)).transpose() - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double det = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
    total += 2.0 * std::atan2(det, den);
  }
  return total / (4.0 * std::numbers::pi);
}

}  // namespace aura
