#include "core/geometry/mesh_topology.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdint>
#include <numeric>
#include <sstream>
#include <unordered_map>

namespace aura {
namespace {

// One directed use of an undirected edge by a face.
struct HalfEdge {
  std::uint64_t key;  // min(u, v) * 2^32 + max(u, v)
  int from, to;
};

std::uint64_t EdgeKey(int u, int v) {
  const auto lo = static_cast<std::uint64_t>(std::min(u, v));
  const auto hi = static_cast<std::uint64_t>(std::max(u, v));
  return (lo << 32) | hi;
}

// Half-edges sorted by key, so the uses of one undirected edge are adjacent.
std::vector<HalfEdge> SortedHalfEdges(const Triangles& F) {
  std::vector<HalfEdge> h;
  h.reserve(static_cast<std::size_t>(F.rows()) * 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    for (int c = 0; c < 3; ++c) {
      const int u = F(f, c), v = F(f, (c + 1) % 3);
      if (u != v) h.push_back({EdgeKey(u, v), u, v});
    }
  }
  std::sort(h.begin(), h.end(), [](const HalfEdge& a, const HalfEdge& b) { return a.key < b.key; });
  return h;
}

int Find(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

// Number of edge-connected fans of faces around each vertex, summed as the count of vertices
// with more than one fan. Corners at vertex v are joined when their faces share an edge at v,
// i.e. when they have a neighbour w in common.
int CountNonmanifoldVertices(const Triangles& F, int num_vertices) {
  std::vector<int> start(static_cast<std::size_t>(num_vertices) + 1, 0);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int c = 0; c < 3; ++c) ++start[F(f, c) + 1];
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<int> corner_face(static_cast<std::size_t>(start.back()));
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int c = 0; c < 3; ++c) corner_face[fill[F(f, c)]++] = static_cast<int>(f);

  int count = 0;
  std::vector<int> parent;
  std::unordered_map<int, int> corner_of_neighbour;
  for (int v = 0; v < num_vertices; ++v) {
    const int n = start[v + 1] - start[v];
    if (n <= 1) continue;
    parent.resize(static_cast<std::size_t>(n));
    std::iota(parent.begin(), parent.end(), 0);
    corner_of_neighbour.clear();
    for (int i = 0; i < n; ++i) {
      const int f = corner_face[start[v] + i];
      for (int c = 0; c < 3; ++c) {
        const int w = F(f, c);
        if (w == v) continue;
        const auto [it, inserted] = corner_of_neighbour.try_emplace(w, i);
        if (!inserted) parent[Find(parent, i)] = Find(parent, it->second);
      }
    }
    int fans = 0;
    for (int i = 0; i < n; ++i) fans += Find(parent, i) == i;
    count += fans > 1;
  }
  return count;
}

}  // namespace

std::string MeshTopologyReport::Describe() const {
  std::ostringstream s;
  s << (closed_manifold() ? "closed manifold" : "NOT a closed manifold") << ", " << components
    << (components == 1 ? " component" : " components") << ", chi=" << euler_characteristic;
  if (!closed_manifold()) {
    s << " (boundary edges " << boundary_edges << ", non-manifold edges " << nonmanifold_edges
      << ", inconsistent edges " << inconsistent_edges << ", non-manifold vertices "
      << nonmanifold_vertices << ", degenerate faces " << degenerate_faces << ")";
  }
  return s.str();
}

MeshTopologyReport AnalyzeTopology(const TriMesh& mesh) {
  const Triangles& F = mesh.F;
  const int num_vertices = static_cast<int>(mesh.V.rows());
  MeshTopologyReport r;

  std::vector<char> used(static_cast<std::size_t>(num_vertices), 0);
  std::vector<int> parent(static_cast<std::size_t>(num_vertices));
  std::iota(parent.begin(), parent.end(), 0);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const int a = F(f, 0), b = F(f, 1), c = F(f, 2);
    used[a] = used[b] = used[c] = 1;
    parent[Find(parent, b)] = Find(parent, a);
    parent[Find(parent, c)] = Find(parent, a);
    r.degenerate_faces += (a == b || b == c || c == a);
  }
  int num_used = 0;
  for (int v = 0; v < num_vertices; ++v) {
    num_used += used[v];
    r.components += used[v] && Find(parent, v) == v;
  }

  const std::vector<HalfEdge> h = SortedHalfEdges(F);
  int num_edges = 0;
  for (std::size_t i = 0; i < h.size();) {
    std::size_t j = i;
    while (j < h.size() && h[j].key == h[i].key) ++j;
    ++num_edges;
    const std::size_t uses = j - i;
    if (uses == 1) ++r.boundary_edges;
    if (uses >= 3) ++r.nonmanifold_edges;
    if (uses == 2 && h[i].from == h[i + 1].from) ++r.inconsistent_edges;
    i = j;
  }
  r.euler_characteristic = num_used - num_edges + static_cast<int>(F.rows());
  r.nonmanifold_vertices = CountNonmanifoldVertices(F, num_vertices);
  return r;
}

double EnclosedVolume(const TriMesh& mesh) {
  if (mesh.V.rows() == 0) return 0.0;
  const Eigen::Vector3d o = mesh.V.row(0).transpose();
  double six_volume = 0.0;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)).transpose() - o;
    const Eigen::Vector3d b = mesh.V.row(mesh.F(f, 1)).transpose() - o;
    const Eigen::Vector3d c = mesh.V.row(mesh.F(f, 2)).transpose() - o;
    six_volume += a.dot(b.cross(c));
  }
  return six_volume / 6.0;
}

double SurfaceArea(const TriMesh& mesh) {
  double twice_area = 0.0;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)).transpose();
    const Eigen::Vector3d b = mesh.V.row(mesh.F(f, 1)).transpose();
    const Eigen::Vector3d c = mesh.V.row(mesh.F(f, 2)).transpose();
    twice_area += (b - a).cross(c - a).norm();
  }
  return 0.5 * twice_area;
}

std::vector<std::vector<int>> BoundaryLoops(const TriMesh& mesh) {
  const std::vector<HalfEdge> h = SortedHalfEdges(mesh.F);
  // Boundary half-edges, indexed by their start vertex (a multimap: pinched vertices start
  // more than one).
  std::unordered_multimap<int, int> next_of;
  for (std::size_t i = 0; i < h.size();) {
    std::size_t j = i;
    while (j < h.size() && h[j].key == h[i].key) ++j;
    if (j - i == 1) next_of.emplace(h[i].from, h[i].to);
    i = j;
  }
  std::vector<std::vector<int>> loops;
  while (!next_of.empty()) {
    std::vector<int> loop;
    const int first = next_of.begin()->first;
    int v = first;
    // Walk until back at the start; an open chain (not possible on a valid edge set but
    // possible with inconsistent orientation) ends when no edge leaves v.
    while (true) {
      const auto it = next_of.find(v);
      if (it == next_of.end()) break;
      loop.push_back(v);
      v = it->second;
      next_of.erase(it);
      if (v == first) break;
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

}  // namespace aura
