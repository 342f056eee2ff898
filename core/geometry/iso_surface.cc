#include "core/geometry/iso_surface.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace aura {
namespace {

// Cube corner c in 0..7 has offset (c & 1, (c >> 1) & 1, (c >> 2) & 1).
Eigen::Vector3i CornerOffset(int c) { return {c & 1, (c >> 1) & 1, (c >> 2) & 1}; }

// The 6 Kuhn tetrahedra of a cube: for each permutation (a, b, c) of the axes, the path
// 000 -> e_a -> e_a + e_b -> 111. Every tetrahedron edge joins a lower corner p to p + d with
// d in {0,1}^3, which is what makes the edge key below well defined. Odd permutations give
// negatively oriented tetrahedra; those are flipped so all 6 are positive and the
// orientation tables below apply to each.
std::array<std::array<int, 4>, 6> KuhnTetrahedra() {
  const int perms[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};
  std::array<std::array<int, 4>, 6> tets{};
  for (int t = 0; t < 6; ++t) {
    const int c1 = 1 << perms[t][0];
    const int c2 = c1 | (1 << perms[t][1]);
    tets[t] = {0, c1, c2, 7};
    if (t >= 3) std::swap(tets[t][2], tets[t][3]);  // odd permutation: restore orientation
  }
  return tets;
}

class Extractor {
 public:
  Extractor(const ScalarGrid& grid, double iso) : grid_(grid), iso_(iso) {}

  TriMesh Run() {
    const Eigen::Vector3i& n = grid_.dims;
    const auto tets = KuhnTetrahedra();
    for (int k = 0; k + 1 < n.z(); ++k) {
      for (int j = 0; j + 1 < n.y(); ++j) {
        for (int i = 0; i + 1 < n.x(); ++i) {
          Eigen::Vector3i corner[8];
          bool inside[8];
          int num_inside = 0;
          for (int c = 0; c < 8; ++c) {
            corner[c] = Eigen::Vector3i(i, j, k) + CornerOffset(c);
            inside[c] = grid_.At(corner[c].x(), corner[c].y(), corner[c].z()) < iso_;
            num_inside += inside[c];
          }
          if (num_inside == 0 || num_inside == 8) continue;  // the surface misses this cell
          for (const auto& tet : tets) {
            std::array<Eigen::Vector3i, 4> p;
            std::array<bool, 4> in;
            for (int v = 0; v < 4; ++v) {
              p[v] = corner[tet[v]];
              in[v] = inside[tet[v]];
            }
            March(p, in);
          }
        }
      }
    }
    TriMesh mesh;
    mesh.V.resize(static_cast<Eigen::Index>(positions_.size()), 3);
    for (std::size_t v = 0; v < positions_.size(); ++v) {
      mesh.V.row(static_cast<Eigen::Index>(v)) = positions_[v].transpose();
    }
    mesh.F.resize(static_cast<Eigen::Index>(faces_.size()), 3);
    for (std::size_t f = 0; f < faces_.size(); ++f) {
      mesh.F.row(static_cast<Eigen::Index>(f)) << faces_[f][0], faces_[f][1], faces_[f][2];
    }
    return mesh;
  }

 private:
  // Emits the triangles of one positively oriented tetrahedron p[0..3].
  void March(const std::array<Eigen::Vector3i, 4>& p, const std::array<bool, 4>& in) {
    const int num_inside = in[0] + in[1] + in[2] + in[3];
    if (num_inside == 0 || num_inside == 4) return;
    if (num_inside == 1 || num_inside == 3) {
      // The lone vertex s (the only inside one, or the only outside one). For a positive
      // tetrahedron (a,b,c,d), triangle (ab, ac, ad) faces away from a; these even
      // permutations put each vertex first while keeping the orientation positive.
      static constexpr int kLoneFirst[4][4] = {{0, 1, 2, 3}, {1, 0, 3, 2}, {2, 3, 0, 1},
                                               {3, 2, 1, 0}};
      int s = 0;
      while (in[s] != (num_inside == 1)) ++s;
      const int* q = kLoneFirst[s];
      const int e1 = EdgeVertex(p[q[0]], p[q[1]]);
      const int e2 = EdgeVertex(p[q[0]], p[q[2]]);
      const int e3 = EdgeVertex(p[q[0]], p[q[3]]);
      // Normals must leave the inside: away from a lone inside vertex, toward a lone outside.
      if (num_inside == 1) {
        faces_.push_back({e1, e2, e3});
      } else {
        faces_.push_back({e1, e3, e2});
      }
      return;
    }
    // Two inside (a, b), two outside (c, d), with (a,b,c,d) an even permutation. The cut is the
    // quad ac-ad-bd-bc, split along ac-bd; this order faces toward c and d (outside). The
    // split diagonal is interior to the tetrahedron, so its choice cannot crack the surface.
    static constexpr int kPairFirst[6][4] = {{0, 1, 2, 3}, {0, 2, 3, 1}, {0, 3, 1, 2},
                                             {1, 2, 0, 3}, {1, 3, 2, 0}, {2, 3, 0, 1}};
    for (const auto& q : kPairFirst) {
      if (!in[q[0]] || !in[q[1]]) continue;
      const int ac = EdgeVertex(p[q[0]], p[q[2]]);
      const int ad = EdgeVertex(p[q[0]], p[q[3]]);
      const int bd = EdgeVertex(p[q[1]], p[q[3]]);
      const int bc = EdgeVertex(p[q[1]], p[q[2]]);
      faces_.push_back({ac, ad, bd});
      faces_.push_back({ac, bd, bc});
      return;
    }
    assert(false && "ExtractIsoSurface: no 2-2 case matched");
  }

  // The output vertex on the grid edge between samples a and b (one inside, one outside),
  // created on first use. Key: lower sample's index * 8 + direction code, unique per edge.
  int EdgeVertex(const Eigen::Vector3i& a, const Eigen::Vector3i& b) {
    const Eigen::Vector3i& lo = (a.array() <= b.array()).all() ? a : b;
    const Eigen::Vector3i& hi = (&lo == &a) ? b : a;
    const Eigen::Vector3i d = hi - lo;
    const std::uint64_t key = static_cast<std::uint64_t>(grid_.Index(lo.x(), lo.y(), lo.z())) * 8u +
                              static_cast<std::uint64_t>(d.x() | (d.y() << 1) | (d.z() << 2));
    const auto [it, inserted] = vertex_of_edge_.try_emplace(key, static_cast<int>(positions_.size()));
    if (inserted) {
      const double va = grid_.At(lo.x(), lo.y(), lo.z());
      const double vb = grid_.At(hi.x(), hi.y(), hi.z());
      // va != vb since exactly one is < iso. Clamping t away from 0 and 1 keeps every vertex
      // strictly inside its edge, which is what guarantees non-degenerate triangles; it moves a
      // vertex by at most kMinT * edge length.
      constexpr double kMinT = 1e-6;
      const double t = std::clamp((iso_ - va) / (vb - va), kMinT, 1.0 - kMinT);
      const Eigen::Vector3d pa = grid_.Point(lo.x(), lo.y(), lo.z());
      const Eigen::Vector3d pb = grid_.Point(hi.x(), hi.y(), hi.z());
      positions_.push_back(pa + t * (pb - pa));
    }
    return it->second;
  }

  const ScalarGrid& grid_;
  const double iso_;
  std::unordered_map<std::uint64_t, int> vertex_of_edge_;
  std::vector<Eigen::Vector3d> positions_;
  std::vector<std::array<int, 3>> faces_;
};

}  // namespace

TriMesh ExtractIsoSurface(const ScalarGrid& grid, double iso) {
  assert(grid.values.size() == grid.NumSamples() && "ExtractIsoSurface: values/dims mismatch");
  if (grid.dims.minCoeff() < 2) return {};
  return Extractor(grid, iso).Run();
}

}  // namespace aura
