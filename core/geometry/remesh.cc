#include "core/geometry/remesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <tbb/parallel_for.h>

namespace aura {
namespace {

using Vec3 = Eigen::Vector3d;

// Face list plus vertex-to-face incidence; dead faces/vertices are flagged, compacted at the end.
class EditableMesh {
 public:
  // exact_sizes false: the sizing field is evaluated once per cell of a grid three mean edge
  // lengths wide (at the cell centre) instead of at every vertex, for the decimation pre-pass
  // (whose thresholds are far from the 4/5 collapse bound, so a few percent do not matter).
  EditableMesh(const TriMesh& m, const RemeshOptions& opt, bool exact_sizes = true) : opt_(opt) {
    V_.resize(static_cast<size_t>(m.V.rows()));
    for (int v = 0; v < m.V.rows(); ++v) V_[v] = m.V.row(v).transpose();
    F_.resize(static_cast<size_t>(m.F.rows()));
    for (int f = 0; f < m.F.rows(); ++f) F_[f] = {m.F(f, 0), m.F(f, 1), m.F(f, 2)};
    face_alive_.assign(F_.size(), true);
    vert_alive_.assign(V_.size(), true);
    std::vector<int> valence(V_.size(), 0);
    for (const auto& t : F_)
      for (int v : t) ++valence[v];
    VF_.resize(V_.size());
    for (size_t v = 0; v < V_.size(); ++v) VF_[v].reserve(static_cast<size_t>(valence[v]));
    for (int f = 0; f < static_cast<int>(F_.size()); ++f)
      for (int v : F_[f]) VF_[v].push_back(f);
    if (exact_sizes) {
      UpdateAllSizes();
    } else {
      ApproximateSizes();
    }
  }

  void ApproximateSizes() {
    L_.assign(V_.size(), 0.0);
    if (V_.empty() || F_.empty()) return;
    double edge_sum = 0;
    for (const auto& t : F_)
      for (int i = 0; i < 3; ++i) edge_sum += Length(t[i], t[(i + 1) % 3]);
    const double cell = 3.0 * edge_sum / (3.0 * static_cast<double>(F_.size()));
    Eigen::AlignedBox3d box;
    for (const Vec3& p : V_) box.extend(p);
    auto cell_of = [&](const Vec3& p) {
      const Eigen::Array3d q = ((p - box.min()) / cell).array().floor();
      return (static_cast<std::uint64_t>(q.x()) << 42) | (static_cast<std::uint64_t>(q.y()) << 21) |
             static_cast<std::uint64_t>(q.z());
    };
    if (cell <= 0 || ((box.max() - box.min()) / cell).maxCoeff() >= (1 << 21) - 1) {
      UpdateAllSizes();  // degenerate or huge extent: no cache
      return;
    }
    std::vector<std::uint64_t> key(V_.size());
    tbb::parallel_for(0, static_cast<int>(V_.size()), [&](int v) { key[v] = cell_of(V_[v]); });
    std::vector<std::uint64_t> cells = key;
    std::sort(cells.begin(), cells.end());
    cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
    std::vector<double> size(cells.size());
    tbb::parallel_for(0, static_cast<int>(cells.size()), [&](int c) {
      const std::uint64_t k = cells[c];
      const Vec3 q(static_cast<double>(k >> 42), static_cast<double>((k >> 21) & ((1u << 21) - 1)),
                   static_cast<double>(k & ((1u << 21) - 1)));
      size[c] = opt_.target_edge_length(box.min() + cell * (q + Vec3::Constant(0.5)));
    });
    tbb::parallel_for(0, static_cast<int>(V_.size()), [&](int v) {
      L_[v] = size[std::lower_bound(cells.begin(), cells.end(), key[v]) - cells.begin()];
    });
  }

  void UpdateAllSizes() {
    L_.resize(V_.size());
    tbb::parallel_for(0, static_cast<int>(V_.size()), [&](int v) {
      if (vert_alive_[v]) L_[v] = opt_.target_edge_length(V_[v]);
    });
  }

  // Unique undirected edges (a < b) of live faces.
  std::vector<std::pair<int, int>> Edges() const {
    std::vector<std::pair<int, int>> e;
    e.reserve(F_.size() * 3);
    for (size_t f = 0; f < F_.size(); ++f) {
      if (!face_alive_[f]) continue;
      for (int i = 0; i < 3; ++i) {
        const int a = F_[f][i], b = F_[f][(i + 1) % 3];
        e.emplace_back(std::min(a, b), std::max(a, b));
      }
    }
    std::sort(e.begin(), e.end());
    e.erase(std::unique(e.begin(), e.end()), e.end());
    return e;
  }

  double Target(int a, int b) const { return 0.5 * (L_[a] + L_[b]); }
  double Length(int a, int b) const { return (V_[a] - V_[b]).norm(); }

  // The (up to two) live faces holding edge (a, b).
  int EdgeFaces(int a, int b, int out[2]) const {
    int n = 0;
    for (int f : VF_[a]) {
      const auto& t = F_[f];
      if (t[0] == b || t[1] == b || t[2] == b) {
        if (n < 2) out[n] = f;
        ++n;
      }
    }
    return n;
  }

  void Neighbors(int a, std::vector<int>* out) const {
    out->clear();
    for (int f : VF_[a])
      for (int v : F_[f])
        if (v != a) out->push_back(v);
    std::sort(out->begin(), out->end());
    out->erase(std::unique(out->begin(), out->end()), out->end());
  }
  int Valence(int a) const { return static_cast<int>(VF_[a].size()); }  // closed: #faces

  // Vertex opposite to edge (a, b) in face f, and whether f traverses a -> b.
  int Opposite(int f, int a, int b) const {
    for (int v : F_[f])
      if (v != a && v != b) return v;
    return -1;
  }

  Vec3 FaceNormal(const std::array<int, 3>& t) const {
    return (V_[t[1]] - V_[t[0]]).cross(V_[t[2]] - V_[t[0]]);
  }

  bool SplitEdge(int a, int b) {
    int fs[2];
    if (EdgeFaces(a, b, fs) != 2) return false;
    const int m = static_cast<int>(V_.size());
    V_.push_back(0.5 * (V_[a] + V_[b]));
    vert_alive_.push_back(true);
    VF_.emplace_back();
    L_.push_back(opt_.target_edge_length(V_[m]));
    for (int f : fs) {
      auto& t = F_[f];
      int i = 0;
      while (!((t[i] == a || t[i] == b) && (t[(i + 1) % 3] == a || t[(i + 1) % 3] == b))) ++i;
      const int u = t[i], w = t[(i + 1) % 3], c = t[(i + 2) % 3];
      t = {u, m, c};
      const int g = static_cast<int>(F_.size());
      F_.push_back({m, w, c});
      face_alive_.push_back(true);
      Erase(&VF_[w], f);
      VF_[w].push_back(g);
      VF_[c].push_back(g);
      VF_[m].push_back(f);
      VF_[m].push_back(g);
    }
    return true;
  }

  // Collapses a into b, moving b to p. Returns false (and changes nothing) if unsafe.
  // exact_size: evaluate the sizing field at p; otherwise interpolate the endpoints' values
  // (the decimation pre-pass, which refreshes all sizes when it ends).
  bool CollapseEdge(int a, int b, const Vec3& p, double max_len, bool exact_size = true) {
    int fs[2];
    if (EdgeFaces(a, b, fs) != 2) return false;
    const int c = Opposite(fs[0], a, b), d = Opposite(fs[1], a, b);
    if (c == d || Valence(c) <= 3 || Valence(d) <= 3) return false;
    if (Valence(a) + Valence(b) - 4 < 3) return false;
    // Link condition: a and b share exactly the two neighbours c and d. Marks instead of
    // sorted neighbour sets: this runs ~10^5 times when decimating an iso-surface.
    if (mark_.size() < V_.size()) mark_.resize(V_.size(), 0);
    stamp_ += 2;
    for (int f : VF_[a])
      for (int n : F_[f]) {
        if (n == a) continue;
        if ((V_[n] - p).norm() > max_len && n != b) return false;
        mark_[n] = stamp_;
      }
    int common = 0;
    for (int f : VF_[b])
      for (int n : F_[f]) {
        if (n == b) continue;
        if ((V_[n] - p).norm() > max_len && n != a) return false;
        if (mark_[n] == stamp_) {
          mark_[n] = stamp_ + 1;
          ++common;
        }
      }
    if (common != 2) return false;
    // No fold: every surviving face around a or b keeps its orientation.
    for (int v : {a, b}) {
      for (int f : VF_[v]) {
        if (f == fs[0] || f == fs[1]) continue;
        std::array<int, 3> t = F_[f];
        const Vec3 n_old = FaceNormal(t);
        Vec3 n_new;
        {
          const Vec3 q0 = (t[0] == a || t[0] == b) ? p : V_[t[0]];
          const Vec3 q1 = (t[1] == a || t[1] == b) ? p : V_[t[1]];
          const Vec3 q2 = (t[2] == a || t[2] == b) ? p : V_[t[2]];
          n_new = (q1 - q0).cross(q2 - q0);
        }
        const double ln = n_new.norm(), lo = n_old.norm();
        if (ln < 1e-16) return false;
        if (lo > 1e-16 && n_old.dot(n_new) < 0.34 * lo * ln) return false;
      }
    }
    for (int f : fs) {
      face_alive_[f] = false;
      for (int v : F_[f]) Erase(&VF_[v], f);
    }
    for (int f : VF_[a]) {
      for (int& v : F_[f])
        if (v == a) v = b;
      VF_[b].push_back(f);
    }
    VF_[a].clear();
    vert_alive_[a] = false;
    V_[b] = p;
    L_[b] = exact_size ? opt_.target_edge_length(p) : 0.5 * (L_[a] + L_[b]);
    return true;
  }

  bool FlipEdge(int a, int b) {
    int fs[2];
    if (EdgeFaces(a, b, fs) != 2) return false;
    // Orient: fs[0] traverses a -> b.
    auto traverses = [&](int f, int u, int w) {
      const auto& t = F_[f];
      for (int i = 0; i < 3; ++i)
        if (t[i] == u && t[(i + 1) % 3] == w) return true;
      return false;
    };
    if (!traverses(fs[0], a, b)) std::swap(fs[0], fs[1]);
    const int c = Opposite(fs[0], a, b), d = Opposite(fs[1], a, b);
    if (c == d || Valence(a) <= 3 || Valence(b) <= 3) return false;
    for (int f : VF_[c])
      for (int v : F_[f])
        if (v == d) return false;  // edge c-d exists already
    auto dev = [](int val) { return (val - 6) * (val - 6); };
    const int before = dev(Valence(a)) + dev(Valence(b)) + dev(Valence(c)) + dev(Valence(d));
    const int after =
        dev(Valence(a) - 1) + dev(Valence(b) - 1) + dev(Valence(c) + 1) + dev(Valence(d) + 1);
    if (after >= before) return false;
    const std::array<int, 3> t0 = {a, d, c}, t1 = {d, b, c};
    const Vec3 n_ref = FaceNormal(F_[fs[0]]).normalized() + FaceNormal(F_[fs[1]]).normalized();
    const Vec3 n0 = FaceNormal(t0), n1 = FaceNormal(t1);
    if (n0.norm() < 1e-16 || n1.norm() < 1e-16) return false;
    const Vec3 u0 = n0.normalized(), u1 = n1.normalized();
    if (u0.dot(n_ref) < 0.5 || u1.dot(n_ref) < 0.5 || u0.dot(u1) < 0.7) return false;
    F_[fs[0]] = t0;
    F_[fs[1]] = t1;
    Erase(&VF_[a], fs[1]);
    Erase(&VF_[b], fs[0]);
    VF_[c].push_back(fs[1]);
    VF_[d].push_back(fs[0]);
    return true;
  }

  void SplitLong() {
    for (const auto& [a, b] : Edges())
      if (Length(a, b) > 4.0 / 3.0 * Target(a, b)) SplitEdge(a, b);
  }

  int CollapseShort() {
    int n = 0;
    for (const auto& [a, b] : Edges()) {
      if (!vert_alive_[a] || !vert_alive_[b]) continue;
      const double target = Target(a, b);
      if (Length(a, b) >= 0.8 * target) continue;
      const Vec3 mid = 0.5 * (V_[a] + V_[b]);
      if (CollapseEdge(a, b, mid, 4.0 / 3.0 * target)) ++n;
    }
    return n;
  }

  // One sweep of the coarse decimation pre-pass: collapses, to its midpoint, every edge
  // shorter than `ratio` times its target that passes the safety checks. Each undirected edge
  // of the closed manifold is visited once, from the face that traverses it from the smaller
  // to the larger index, in face order: no edge list is built or sorted.
  int DecimatePass(double ratio) {
    int n = 0;
    const int num_faces = static_cast<int>(F_.size());
    for (int f = 0; f < num_faces; ++f) {
      for (int i = 0; i < 3; ++i) {
        if (!face_alive_[f]) break;
        const int a = F_[f][i], b = F_[f][(i + 1) % 3];
        if (a > b) continue;
        const double target = Target(a, b);
        if ((V_[a] - V_[b]).squaredNorm() >= ratio * ratio * target * target) continue;
        if (CollapseEdge(a, b, 0.5 * (V_[a] + V_[b]), 4.0 / 3.0 * target, /*exact_size=*/false)) ++n;
      }
    }
    return n;
  }

  // Median over faces of (first edge length / its target): ~1 for a mesh at the target
  // resolution, ~0.1 for a marching-tetrahedra iso-surface of the body.
  double MedianEdgeRatio() const {
    std::vector<double> ratio;
    ratio.reserve(F_.size());
    for (size_t f = 0; f < F_.size(); ++f)
      if (face_alive_[f]) ratio.push_back(Length(F_[f][0], F_[f][1]) / Target(F_[f][0], F_[f][1]));
    if (ratio.empty()) return 1.0;
    std::nth_element(ratio.begin(), ratio.begin() + ratio.size() / 2, ratio.end());
    return ratio[ratio.size() / 2];
  }

  void FlipAll() {
    for (const auto& [a, b] : Edges()) FlipEdge(a, b);
  }

  void RelaxAndProject() {
    std::vector<Vec3> next(V_.size());
    tbb::parallel_for(0, static_cast<int>(V_.size()), [&](int v) {
      if (!vert_alive_[v]) return;
      Vec3 normal = Vec3::Zero(), centroid = Vec3::Zero();
      double wsum = 0;
      for (int f : VF_[v]) {
        const auto& t = F_[f];
        const Vec3 n = FaceNormal(t);
        const double area = 0.5 * n.norm();
        normal += n;
        // Area-weighted face centroids, sized by the target (Botsch-Kobbelt's weighting).
        const double w = area * L_[t[0]] * L_[t[1]] * L_[t[2]];
        centroid += w * (V_[t[0]] + V_[t[1]] + V_[t[2]]) / 3.0;
        wsum += w;
      }
      Vec3 p = V_[v];
      if (wsum > 0 && normal.norm() > 0) {
        normal.normalize();
        const Vec3 delta = centroid / wsum - p;
        p += opt_.relaxation * (delta - normal.dot(delta) * normal);
      }
      next[v] = opt_.project ? opt_.project(p) : p;
    });
    for (size_t v = 0; v < V_.size(); ++v)
      if (vert_alive_[v]) V_[v] = next[v];
    UpdateAllSizes();
  }

  int NumAlive() const { return static_cast<int>(std::count(vert_alive_.begin(), vert_alive_.end(), true)); }

  TriMesh Compact() const {
    std::vector<int> remap(V_.size(), -1);
    int nv = 0;
    for (size_t v = 0; v < V_.size(); ++v)
      if (vert_alive_[v] && !VF_[v].empty()) remap[v] = nv++;
    TriMesh out;
    out.V.resize(nv, 3);
    for (size_t v = 0; v < V_.size(); ++v)
      if (remap[v] >= 0) out.V.row(remap[v]) = V_[v].transpose();
    int nf = 0;
    for (size_t f = 0; f < F_.size(); ++f) nf += face_alive_[f];
    out.F.resize(nf, 3);
    int k = 0;
    for (size_t f = 0; f < F_.size(); ++f) {
      if (!face_alive_[f]) continue;
      for (int i = 0; i < 3; ++i) out.F(k, i) = remap[F_[f][i]];
      ++k;
    }
    return out;
  }

 private:
  static void Erase(std::vector<int>* list, int x) {
    auto it = std::find(list->begin(), list->end(), x);
    if (it != list->end()) {
      *it = list->back();
      list->pop_back();
    }
  }

  const RemeshOptions& opt_;
  std::vector<Vec3> V_;
  std::vector<std::array<int, 3>> F_;
  std::vector<bool> face_alive_, vert_alive_;
  std::vector<std::vector<int>> VF_;
  std::vector<double> L_;
  std::vector<int> mark_;  // link-condition marks, see CollapseEdge
  int stamp_ = 0;
};

}  // namespace

TriMesh Remesh(const TriMesh& input, const RemeshOptions& options) {
  // Coarse-to-fine: an input much finer than the sizing field (an iso-surface with ~80x the
  // target vertex count) is first decimated by cheap sweeps with a rising length threshold,
  // which approximate shortest-edge-first order, down to edges of ~0.6 of the target (~2.5x
  // the final vertex count). The isotropic iterations below then start from a mesh near the
  // target resolution instead of spending most of their time on one-at-a-time collapses of
  // the fine input. Only inputs whose median edge is below half its target are pre-decimated;
  // others (a badly shaped mesh near the target resolution) go straight to the iterations,
  // exactly as without the pre-pass.
  TriMesh coarse;
  bool decimated = false;
  {
    EditableMesh fine(input, options, /*exact_sizes=*/false);
    if (fine.MedianEdgeRatio() < 0.5) {
      for (const double ratio : {0.2, 0.3, 0.4, 0.5, 0.6}) fine.DecimatePass(ratio);
      coarse = fine.Compact();
      decimated = true;
    }
  }
  // Rebuilt from the compacted mesh: exact sizes, and no dead entries for every later sweep
  // to skip.
  EditableMesh mesh(decimated ? coarse : input, options);
  for (int it = 0; it < options.iterations; ++it) {
    mesh.SplitLong();
    // Repeat collapses while they make progress: a fine input (an iso-surface) may need to
    // lose most of its vertices, and one pass only removes an independent-ish set.
    for (int pass = 0; pass < 8; ++pass) {
      const int before = mesh.NumAlive();
      const int n = mesh.CollapseShort();
      if (n < 0.01 * before) break;
    }
    mesh.FlipAll();
    mesh.RelaxAndProject();
  }
  return mesh.Compact();
}

double MinimumAngle(const TriMesh& mesh) {
  double best = M_PI;
  for (int f = 0; f < mesh.F.rows(); ++f) {
    for (int i = 0; i < 3; ++i) {
      const Vec3 p = mesh.V.row(mesh.F(f, i)).transpose();
      const Vec3 e1 = mesh.V.row(mesh.F(f, (i + 1) % 3)).transpose() - p;
      const Vec3 e2 = mesh.V.row(mesh.F(f, (i + 2) % 3)).transpose() - p;
      const double angle = std::atan2(e1.cross(e2).norm(), e1.dot(e2));
      best = std::min(best, angle);
    }
  }
  return best;
}

}  // namespace aura
