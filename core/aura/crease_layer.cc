#include "core/aura/crease_layer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <unordered_map>

#include <Eigen/Geometry>

#include "core/aura/aura_mesh.h"
#include "core/geometry/tetrahedron.h"

namespace aura {
namespace {

// Outward faces of a positive tet (a, b, c, d): face i is opposite vertex i.
constexpr int kTetFaces[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

// The (at most two) tets on each face of T, kept current while tets are replaced in place.
class FaceAdjacency : public std::map<FaceKey, std::array<int, 2>> {
 public:
  explicit FaceAdjacency(const Tetrahedra& T) : T_(T) {
    for (int t = 0; t < T.rows(); ++t) Add(t);
  }
  void Add(int t) {
    for (const auto& f : kTetFaces) {
      auto [it, inserted] = try_emplace(Key(t, f), std::array<int, 2>{-1, -1});
      (it->second[0] < 0 ? it->second[0] : it->second[1]) = t;
    }
  }
  void Remove(int t) {
    for (const auto& f : kTetFaces) {
      auto& e = (*this)[Key(t, f)];
      if (e[0] == t) e[0] = e[1];
      e[1] = -1;
    }
  }

 private:
  FaceKey Key(int t, const int (&f)[3]) const {
    return SortedFaceKey(T_(t, f[0]), T_(t, f[1]), T_(t, f[2]));
  }
  const Tetrahedra& T_;
};


// Angle-weighted unit vertex normals and mean incident edge lengths of a closed mesh.
void VertexNormalsAndEdgeLengths(const TriMesh& m, std::vector<Eigen::Vector3d>* normals,
                                 std::vector<double>* edge_length) {
  const int nv = static_cast<int>(m.V.rows());
  normals->assign(nv, Eigen::Vector3d::Zero());
  edge_length->assign(nv, 0.0);
  std::vector<int> count(nv, 0);
  for (int f = 0; f < m.F.rows(); ++f) {
    const Eigen::Vector3d n =
        (m.V.row(m.F(f, 1)) - m.V.row(m.F(f, 0))).cross(m.V.row(m.F(f, 2)) - m.V.row(m.F(f, 0)))
            .transpose()
            .normalized();
    for (int k = 0; k < 3; ++k) {
      const int a = m.F(f, k), b = m.F(f, (k + 1) % 3), c = m.F(f, (k + 2) % 3);
      const Eigen::Vector3d u = (m.V.row(b) - m.V.row(a)).transpose(),
                            w = (m.V.row(c) - m.V.row(a)).transpose();
      const double angle = std::atan2(u.cross(w).norm(), u.dot(w));
      (*normals)[a] += angle * n;
      // Each undirected edge appears in two faces: count it once per face side, which
      // weights every incident edge equally.
      (*edge_length)[a] += u.norm();
      ++count[a];
    }
  }
  for (int v = 0; v < nv; ++v) {
    (*normals)[v].normalize();
    if (count[v] > 0) (*edge_length)[v] /= count[v];
  }
}

}  // namespace

std::vector<int> AllSkinTets(const Tetrahedra& T, int ns) {
  std::vector<int> out;
  for (int t = 0; t < T.rows(); ++t)
    if (T.row(t).maxCoeff() < ns) out.push_back(t);
  return out;
}

double RayGapToSkin(const TriangleTree& tree, const Eigen::Vector3d& x, const Eigen::Vector3d& n,
                    double max_s) {
  // Sphere tracing: the signed distance is 1-Lipschitz, so stepping by it never jumps over the
  // surface. Start a little off the skin (at s = 0 the distance is 0); stop when within a
  // micrometre-scale tolerance of the skin again, or when the ray dives inside.
  constexpr double kHit = 2e-5, kMinStep = 2e-4;
  double s = 1e-3;
  for (int it = 0; it < 200 && s < max_s; ++it) {
    const double d = tree.SignedDistance(x + s * n);
    if (d < kHit) return s;
    s += std::max(d, kMinStep);
  }
  return std::numeric_limits<double>::infinity();
}

std::vector<Eigen::Vector3d> CreaseLayerPoints(const TriMesh& skin, const TriangleTree& tree,
                                               const std::vector<int>& vertices,
                                               const CreaseLayerOptions& o) {
  std::vector<Eigen::Vector3d> normals;
  std::vector<double> edge;
  VertexNormalsAndEdgeLengths(skin, &normals, &edge);
  struct Candidate {
    Eigen::Vector3d p;
    double h;
    double spacing;  // merge radius
  };
  std::vector<Candidate> cand;
  std::vector<int> verts = vertices;
  std::sort(verts.begin(), verts.end());
  verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
  for (int v : verts) {
    const Eigen::Vector3d x = skin.V.row(v).transpose();
    const double gap = RayGapToSkin(tree, x, normals[v], o.max_gap_m);
    const double h = std::min(o.gap_fraction * gap, o.edge_fraction * edge[v]);
    if (!(h > 0)) continue;
    const Eigen::Vector3d p = x + h * normals[v];
    if (tree.SignedDistance(p) < o.clearance_fraction * h) continue;
    cand.push_back({p, h, o.merge_fraction * edge[v]});
  }
  // Smallest heights first (the tightest creases need their points most), then greedy
  // rejection of points too close to a kept one, with a hash grid of cell = largest radius.
  std::stable_sort(cand.begin(), cand.end(),
                   [](const Candidate& a, const Candidate& b) { return a.h < b.h; });
  double max_spacing = 0;
  for (const Candidate& c : cand) max_spacing = std::max(max_spacing, c.spacing);
  const double cell = std::max(max_spacing, 1e-6);
  auto key = [cell](const Eigen::Vector3d& p) {
    const auto q = (p / cell).array().floor().cast<int64_t>();
    return (q.x() * 73856093) ^ (q.y() * 19349663) ^ (q.z() * 83492791);
  };
  std::unordered_multimap<int64_t, int> grid;
  std::vector<Candidate> kept;
  for (const Candidate& c : cand) {
    bool close = false;
    const auto q = (c.p / cell).array().floor().cast<int64_t>();
    for (int dx = -1; dx <= 1 && !close; ++dx)
      for (int dy = -1; dy <= 1 && !close; ++dy)
        for (int dz = -1; dz <= 1 && !close; ++dz) {
          const Eigen::Vector3d probe = ((q + Eigen::Array<int64_t, 3, 1>(dx, dy, dz)).cast<double>() + 0.5) * cell;
          const auto range = grid.equal_range(key(probe));
          for (auto it = range.first; it != range.second && !close; ++it) {
            const Candidate& k = kept[it->second];
            close = (k.p - c.p).norm() < std::min(k.spacing, c.spacing);
          }
        }
    if (close) continue;
    grid.emplace(key(c.p), static_cast<int>(kept.size()));
    kept.push_back(c);
  }
  std::vector<Eigen::Vector3d> out;
  out.reserve(kept.size());
  for (const Candidate& c : kept) out.push_back(c.p);
  return out;
}

FlipReport FlipOutAllSkinTets(const Vertices& V, int ns, double min_volume_m3,
                              double min_dihedral_deg, Tetrahedra* T_ptr) {
  Tetrahedra& T = *T_ptr;
  FaceAdjacency adj(T);
  auto vtx = [&](int i) -> Eigen::Vector3d { return V.row(i).transpose(); };

  FlipReport rep;
  std::vector<int> todo = AllSkinTets(T, ns);
  for (int k : todo) {
    // Best flip over K's four faces: the one whose worst new tet has the largest dihedral.
    double best_q = -1;
    int best_n = -1, best_face = -1, best_e = -1;
    for (int fi = 0; fi < 4; ++fi) {
      const int x = T(k, kTetFaces[fi][0]), y = T(k, kTetFaces[fi][1]), z = T(k, kTetFaces[fi][2]);
      const auto& e = adj[SortedFaceKey(x, y, z)];
      const int n = e[0] == k ? e[1] : e[0];
      if (n < 0) continue;  // a boundary (skin) face
      int apex = -1;
      for (int i = 0; i < 4; ++i)
        if (T(n, i) != x && T(n, i) != y && T(n, i) != z) apex = T(n, i);
      if (apex < ns) continue;
      const int d = T(k, fi);
      double q = 180;
      for (const auto& [a, b] : {std::pair{x, y}, std::pair{y, z}, std::pair{z, x}}) {
        const double vol = SignedVolume(vtx(a), vtx(b), vtx(d), vtx(apex));
        q = vol > min_volume_m3 ? std::min(q, MinDihedralAngleDeg(vtx(a), vtx(b), vtx(d), vtx(apex)))
                                : -1;
        if (q < 0) break;
      }
      if (q > min_dihedral_deg && q > best_q) best_q = q, best_n = n, best_face = fi, best_e = apex;
    }
    if (best_n < 0) {
      ++rep.remaining;
      continue;
    }
    const int x = T(k, kTetFaces[best_face][0]), y = T(k, kTetFaces[best_face][1]),
              z = T(k, kTetFaces[best_face][2]), d = T(k, best_face);
    adj.Remove(k);
    adj.Remove(best_n);
    T.row(k) << x, y, d, best_e;
    T.row(best_n) << y, z, d, best_e;
    const int t3 = static_cast<int>(T.rows());
    T.conservativeResize(t3 + 1, 4);
    T.row(t3) << z, x, d, best_e;
    adj.Add(k);
    adj.Add(best_n);
    adj.Add(t3);
    ++rep.flips;
  }
  return rep;
}

int StarInsertIntoAllSkinTets(int ns, double min_volume_m3, double min_dihedral_deg,
                              Vertices* V_ptr, Tetrahedra* T_ptr, int* inserted) {
  Vertices& V = *V_ptr;
  Tetrahedra& T = *T_ptr;
  FaceAdjacency adj(T);
  auto vtx = [&](int i) -> Eigen::Vector3d { return V.row(i).transpose(); };

  int left = 0, count = 0;
  for (int k : AllSkinTets(T, ns)) {
    // Cavity: K and its face neighbours (then also theirs, twice, if no point fits), and
    // its boundary faces oriented into the cavity.
    std::vector<int> cavity = {k};
    std::vector<std::array<int, 3>> boundary;
    double best_q = -1;
    Eigen::Vector3d best = Eigen::Vector3d::Zero();
    for (int level = 0; level < 3 && !(best_q > min_dihedral_deg); ++level) {
      const std::vector<int> seeds = cavity;
      for (int s : seeds)
        for (const auto& f : kTetFaces) {
          const auto& e = adj[SortedFaceKey(T(s, f[0]), T(s, f[1]), T(s, f[2]))];
          const int n = e[0] == s ? e[1] : e[0];
          if (n >= 0 && std::find(cavity.begin(), cavity.end(), n) == cavity.end())
            cavity.push_back(n);
        }
      boundary.clear();
      for (int t : cavity)
        for (const auto& f : kTetFaces) {
          const auto& e = adj[SortedFaceKey(T(t, f[0]), T(t, f[1]), T(t, f[2]))];
          const int other = e[0] == t ? e[1] : e[0];
          if (std::find(cavity.begin(), cavity.end(), other) == cavity.end())
            boundary.push_back({T(t, f[0]), T(t, f[2]), T(t, f[1])});  // inward
        }
      // Candidates on the segments from K's centroid toward each other cavity vertex.
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      for (int i = 0; i < 4; ++i) centroid += vtx(T(k, i)) / 4;
      std::vector<Eigen::Vector3d> candidates = {centroid};
      std::vector<Eigen::Vector3d> targets;
      for (int t : cavity)
        for (int i = 0; i < 4; ++i) targets.push_back(vtx(T(t, i)));
      for (const auto& f : boundary) targets.push_back((vtx(f[0]) + vtx(f[1]) + vtx(f[2])) / 3);
      for (const Eigen::Vector3d& target : targets)
        for (double a = 0.05; a < 0.96; a += 0.05)
          candidates.push_back((1 - a) * centroid + a * target);
      best_q = -1;
      for (const Eigen::Vector3d& p : candidates) {
        double q = 180;
        for (const auto& f : boundary) {
          // Inward face (x, y, z) of the cavity: (x, y, z, p) must be positive.
          if (!(SignedVolume(vtx(f[0]), vtx(f[1]), vtx(f[2]), p) > min_volume_m3)) {
            q = -1;
            break;
          }
          q = std::min(q, MinDihedralAngleDeg(vtx(f[0]), vtx(f[1]), vtx(f[2]), p));
        }
        if (q > best_q) best_q = q, best = p;
      }
    }
    if (!(best_q > min_dihedral_deg) || boundary.size() < cavity.size()) {
      ++left;
      continue;
    }
    const int pv = static_cast<int>(V.rows());
    V.conservativeResize(pv + 1, 3);
    V.row(pv) = best.transpose();
    for (int t : cavity) adj.Remove(t);
    const int first_new = static_cast<int>(T.rows());
    T.conservativeResize(first_new + static_cast<int>(boundary.size() - cavity.size()), 4);
    for (size_t i = 0; i < boundary.size(); ++i) {
      const int row = i < cavity.size() ? cavity[i] : first_new + static_cast<int>(i - cavity.size());
      T.row(row) << boundary[i][0], boundary[i][1], boundary[i][2], pv;
      adj.Add(row);
    }
    ++count;
  }
  if (inserted) *inserted = count;
  return left;
}

int SplitSkinChords(const Triangles& skin_faces, int ns, Vertices* V_ptr, Tetrahedra* T_ptr) {
  Vertices& V = *V_ptr;
  Tetrahedra& T = *T_ptr;
  using Edge = std::pair<int, int>;
  const auto key = [](int a, int b) { return a < b ? Edge{a, b} : Edge{b, a}; };
  std::set<Edge> skin_edges;
  for (int f = 0; f < skin_faces.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      skin_edges.insert(key(skin_faces(f, k), skin_faces(f, (k + 1) % 3)));
  std::set<Edge> chords;
  for (int t = 0; t < T.rows(); ++t)
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
        if (T(t, i) < ns && T(t, j) < ns && !skin_edges.count(key(T(t, i), T(t, j))))
          chords.insert(key(T(t, i), T(t, j)));
  if (chords.empty()) return 0;

  std::vector<Eigen::Vector4i> tets(T.rows());
  for (int t = 0; t < T.rows(); ++t) tets[t] = T.row(t).transpose();
  std::vector<std::vector<int>> vertex_tets = TetsAroundVertices(T, static_cast<int>(V.rows()));
  std::vector<Eigen::Vector3d> points(V.rows());
  for (int v = 0; v < V.rows(); ++v) points[v] = V.row(v).transpose();
  for (const auto& [a, b] : chords) {
    // Splitting another chord never removes this one (only the split edge disappears).
    std::vector<int> around;
    for (int t : vertex_tets[a])
      if ((tets[t].array() == b).any()) around.push_back(t);
    // The point on the chord whose halves have the largest minimum dihedral angle (the tets
    // across a narrow gap are flat already; halving them at the midpoint can flatten them
    // further than at a point nearer one side).
    const auto worst_dihedral = [&](const Eigen::Vector3d& p) {
      double worst = 180;
      for (int t : around) {
        for (int keep : {a, b}) {
          Eigen::Vector3d q[4];
          for (int i = 0; i < 4; ++i) {
            const int v = tets[t][i];
            q[i] = (v == a || v == b) && v != keep ? p : points[v];
          }
          worst = std::min(worst, MinDihedralAngleDeg(q[0], q[1], q[2], q[3]));
        }
      }
      return worst;
    };
    Eigen::Vector3d split = 0.5 * (points[a] + points[b]);
    double best = worst_dihedral(split);
    for (double s : {0.4, 0.6, 0.3, 0.7, 0.2, 0.8}) {
      const Eigen::Vector3d p = (1 - s) * points[a] + s * points[b];
      if (const double d = worst_dihedral(p); d > best) best = d, split = p;
    }
    const int m = static_cast<int>(points.size());
    points.push_back(split);
    vertex_tets.emplace_back();
    for (int t : around) {
      // t keeps a's half (b -> m); the new tet takes b's half (a -> m).
      Eigen::Vector4i half_b = tets[t];
      for (int i = 0; i < 4; ++i) {
        if (tets[t][i] == b) tets[t][i] = m;
        if (half_b[i] == a) half_b[i] = m;
      }
      const int n = static_cast<int>(tets.size());
      tets.push_back(half_b);
      auto& around_b = vertex_tets[b];
      *std::find(around_b.begin(), around_b.end(), t) = n;
      for (int i = 0; i < 4; ++i)
        if (half_b[i] != b) vertex_tets[half_b[i]].push_back(n);
      vertex_tets[m].push_back(t);
    }
  }
  V.resize(static_cast<Eigen::Index>(points.size()), 3);
  for (size_t v = 0; v < points.size(); ++v) V.row(v) = points[v].transpose();
  T.resize(static_cast<Eigen::Index>(tets.size()), 4);
  for (size_t t = 0; t < tets.size(); ++t) T.row(t) = tets[t].transpose();
  return static_cast<int>(chords.size());
}

}  // namespace aura
