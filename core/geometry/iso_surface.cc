#include "core/geometry/iso_surface.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cassert>
#include <cstdint>
#include <vector>

namespace aura {
namespace {

// The 6 Kuhn tetrahedra of a cube, as cube corners c in 0..7 with offset
// (c & 1, (c >> 1) & 1, (c >> 2) & 1): for each permutation (a, b, c) of the axes, the path
// 000 -> e_a -> e_a + e_b -> 111. Every tetrahedron edge joins a corner x to a corner y whose
// bits are a superset of x's (offset y - x in {0,1}^3), which is what makes the edge key below
// well defined. Odd permutations give negatively oriented tetrahedra; those are flipped so all
// 6 are positive and the orientation rules in BuildCaseTable apply to each.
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

// What one tetrahedron emits for one inside pattern: the cut edges in the order their
// vertices are first requested (this order defines the output vertex order, so it must not
// change), and up to two triangles as indices into that list.
struct TetCase {
  int num_edges = 0;
  std::array<std::array<std::uint8_t, 2>, 4> edge{};  // (lower corner, upper corner)
  int num_triangles = 0;
  std::array<std::array<std::uint8_t, 3>, 2> triangle{};
};

// table[t][pattern], pattern bit v = tetrahedron t's vertex v is inside.
using CaseTable = std::array<std::array<TetCase, 16>, 6>;

CaseTable BuildCaseTable() {
  CaseTable table{};
  const auto tets = KuhnTetrahedra();
  for (int t = 0; t < 6; ++t) {
    for (int pattern = 0; pattern < 16; ++pattern) {
      TetCase& out = table[t][pattern];
      const int* p = tets[t].data();
      auto add_edge = [&](int u, int v) {
        const int a = p[u], b = p[v];
        const bool a_lower = (a & b) == a;  // a's bits are a subset of b's
        out.edge[out.num_edges] = {static_cast<std::uint8_t>(a_lower ? a : b),
                                   static_cast<std::uint8_t>(a_lower ? b : a)};
        return static_cast<std::uint8_t>(out.num_edges++);
      };
      bool in[4];
      int num_inside = 0;
      for (int v = 0; v < 4; ++v) num_inside += in[v] = (pattern >> v) & 1;
      if (num_inside == 0 || num_inside == 4) continue;
      if (num_inside == 1 || num_inside == 3) {
        // The lone vertex s (the only inside one, or the only outside one). For a positive
        // tetrahedron (a,b,c,d), triangle (ab, ac, ad) faces away from a; these even
        // permutations put each vertex first while keeping the orientation positive.
        static constexpr int kLoneFirst[4][4] = {{0, 1, 2, 3}, {1, 0, 3, 2}, {2, 3, 0, 1},
                                                 {3, 2, 1, 0}};
        int s = 0;
        while (in[s] != (num_inside == 1)) ++s;
        const int* q = kLoneFirst[s];
        const std::uint8_t e1 = add_edge(q[0], q[1]), e2 = add_edge(q[0], q[2]),
                           e3 = add_edge(q[0], q[3]);
        // Normals must leave the inside: away from a lone inside vertex, toward a lone outside.
        out.triangle[0] = num_inside == 1 ? std::array<std::uint8_t, 3>{e1, e2, e3}
                                          : std::array<std::uint8_t, 3>{e1, e3, e2};
        out.num_triangles = 1;
        continue;
      }
      // Two inside (a, b), two outside (c, d), with (a,b,c,d) an even permutation. The cut is
      // the quad ac-ad-bd-bc, split along ac-bd; this order faces toward c and d (outside).
      // The split diagonal is interior to the tetrahedron, so its choice cannot crack the
      // surface.
      static constexpr int kPairFirst[6][4] = {{0, 1, 2, 3}, {0, 2, 3, 1}, {0, 3, 1, 2},
                                               {1, 2, 0, 3}, {1, 3, 2, 0}, {2, 3, 0, 1}};
      bool matched = false;
      for (const auto& q : kPairFirst) {
        if (!in[q[0]] || !in[q[1]]) continue;
        const std::uint8_t ac = add_edge(q[0], q[2]), ad = add_edge(q[0], q[3]),
                           bd = add_edge(q[1], q[3]), bc = add_edge(q[1], q[2]);
        out.triangle[0] = {ac, ad, bd};
        out.triangle[1] = {ac, bd, bc};
        out.num_triangles = 2;
        matched = true;
        break;
      }
      assert(matched && "ExtractIsoSurface: no 2-2 case matched");
      (void)matched;
    }
  }
  return table;
}

const CaseTable& Cases() {
  static const CaseTable table = BuildCaseTable();
  return table;
}

// Open-addressing map from edge key to local vertex index: the weld inside one slab. Much
// cheaper than std::unordered_map for the ~10^6 lookups of a body surface.
class EdgeMap {
 public:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};

  // Index stored under key, or -1.
  int Find(std::uint64_t key) const {
    if (keys_.empty()) return -1;
    for (std::size_t s = Hash(key) & mask_;; s = (s + 1) & mask_) {
      if (keys_[s] == key) return values_[s];
      if (keys_[s] == kEmpty) return -1;
    }
  }
  // The index stored under key; if absent, stores `value` and sets *inserted.
  int FindOrInsert(std::uint64_t key, int value, bool* inserted) {
    if (2 * (size_ + 1) > keys_.size()) Grow();
    std::size_t s = Hash(key) & mask_;
    for (; keys_[s] != kEmpty; s = (s + 1) & mask_) {
      if (keys_[s] == key) {
        *inserted = false;
        return values_[s];
      }
    }
    keys_[s] = key;
    values_[s] = value;
    ++size_;
    *inserted = true;
    return value;
  }

 private:
  static std::size_t Hash(std::uint64_t key) {
    key *= 0x9E3779B97F4A7C15ull;  // Fibonacci hashing: keys of one row are consecutive
    return static_cast<std::size_t>(key ^ (key >> 29));
  }
  void Grow() {
    std::vector<std::uint64_t> old_keys = std::move(keys_);
    std::vector<int> old_values = std::move(values_);
    const std::size_t capacity = std::max<std::size_t>(1024, 2 * old_keys.size());
    keys_.assign(capacity, kEmpty);
    values_.assign(capacity, 0);
    mask_ = capacity - 1;
    for (std::size_t i = 0; i < old_keys.size(); ++i) {
      if (old_keys[i] == kEmpty) continue;
      std::size_t s = Hash(old_keys[i]) & mask_;
      while (keys_[s] != kEmpty) s = (s + 1) & mask_;
      keys_[s] = old_keys[i];
      values_[s] = old_values[i];
    }
  }

  std::vector<std::uint64_t> keys_;
  std::vector<int> values_;
  std::size_t mask_ = 0, size_ = 0;
};

// Cells along x are classified in runs of kRun: a run whose 4 sample rows are all inside or
// all outside is skipped without looking at its cells.
constexpr int kRun = 16;
// Cells along z per parallel task. Only the work split depends on it, never the output.
constexpr int kSlab = 4;

// Per sample row (j, k) and run r: bit 0 set if a sample of the run's range
// [r * kRun, min((r + 1) * kRun, nx - 1)] is inside, bit 1 if one is outside.
std::vector<std::uint8_t> ClassifyRuns(const ScalarGrid& grid, double iso, int num_runs) {
  const int nx = grid.dims.x(), ny = grid.dims.y(), nz = grid.dims.z();
  std::vector<std::uint8_t> flags(static_cast<std::size_t>(ny) * nz * num_runs);
  tbb::parallel_for(0, nz, [&](int k) {
    for (int j = 0; j < ny; ++j) {
      const double* row = grid.values.data() + grid.Index(0, j, k);
      std::uint8_t* out = flags.data() + (static_cast<std::size_t>(k) * ny + j) * num_runs;
      for (int r = 0; r < num_runs; ++r) {
        const int end = std::min((r + 1) * kRun, nx - 1);
        bool any_in = false, any_out = false;
        for (int i = r * kRun; i <= end; ++i) {
          any_in |= row[i] < iso;
          any_out |= row[i] >= iso;
        }
        out[r] = static_cast<std::uint8_t>(any_in | (any_out << 1));
      }
    }
  });
  return flags;
}

// The triangles of cells with z index in [k0, k1), in the reference order (cells by k, j, i;
// tetrahedra in KuhnTetrahedra order), with slab-local vertex indices numbered by first use.
struct Slab {
  int k0 = 0, k1 = 0;
  EdgeMap local_of_key;
  std::vector<std::uint64_t> keys;          // per local vertex
  std::vector<Eigen::Vector3d> positions;   // per local vertex
  std::vector<std::array<int, 3>> faces;    // local indices
  std::vector<int> global;                  // per local vertex, set by the weld
  int first_new = 0;  // global indices [first_new, ...) are this slab's own vertices
};

void ExtractSlab(const ScalarGrid& grid, double iso, const std::vector<std::uint8_t>& run_flags,
                 int num_runs, Slab* slab) {
  const CaseTable& cases = Cases();
  const int nx = grid.dims.x(), ny = grid.dims.y();
  const std::size_t sx = 1, sy = static_cast<std::size_t>(nx),
                    sz = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  std::size_t offset[8];
  for (int c = 0; c < 8; ++c) offset[c] = (c & 1) * sx + ((c >> 1) & 1) * sy + ((c >> 2) & 1) * sz;
  const double* values = grid.values.data();

  auto edge_vertex = [&](std::size_t cell, int lo, int hi) {
    const std::size_t a = cell + offset[lo], b = cell + offset[hi];
    const std::uint64_t key = static_cast<std::uint64_t>(a) * 8u + static_cast<std::uint64_t>(lo ^ hi);
    bool inserted = false;
    const int index = slab->local_of_key.FindOrInsert(key, static_cast<int>(slab->keys.size()), &inserted);
    if (inserted) {
      const int ai = static_cast<int>(a % sy), aj = static_cast<int>((a / sy) % ny),
                ak = static_cast<int>(a / sz);
      const int bi = ai + (hi & 1) - (lo & 1), bj = aj + ((hi >> 1) & 1) - ((lo >> 1) & 1),
                bk = ak + ((hi >> 2) & 1) - ((lo >> 2) & 1);
      const double va = values[a], vb = values[b];
      // va != vb since exactly one is < iso. Clamping t away from 0 and 1 keeps every vertex
      // strictly inside its edge, which is what guarantees non-degenerate triangles; it moves a
      // vertex by at most kMinT * edge length.
      constexpr double kMinT = 1e-6;
      const double t = std::clamp((iso - va) / (vb - va), kMinT, 1.0 - kMinT);
      const Eigen::Vector3d pa = grid.Point(ai, aj, ak);
      const Eigen::Vector3d pb = grid.Point(bi, bj, bk);
      slab->keys.push_back(key);
      slab->positions.push_back(pa + t * (pb - pa));
    }
    return index;
  };

  for (int k = slab->k0; k < slab->k1; ++k) {
    for (int j = 0; j + 1 < ny; ++j) {
      const std::uint8_t* rows[4] = {
          run_flags.data() + (static_cast<std::size_t>(k) * ny + j) * num_runs,
          run_flags.data() + (static_cast<std::size_t>(k) * ny + j + 1) * num_runs,
          run_flags.data() + (static_cast<std::size_t>(k + 1) * ny + j) * num_runs,
          run_flags.data() + (static_cast<std::size_t>(k + 1) * ny + j + 1) * num_runs};
      for (int r = 0; r < num_runs; ++r) {
        if ((rows[0][r] | rows[1][r] | rows[2][r] | rows[3][r]) != 3) continue;  // one-sided
        const int i_end = std::min((r + 1) * kRun, nx - 1);
        for (int i = r * kRun; i < i_end; ++i) {
          const std::size_t cell = grid.Index(i, j, k);
          unsigned inside = 0;
          for (int c = 0; c < 8; ++c) inside |= static_cast<unsigned>(values[cell + offset[c]] < iso) << c;
          if (inside == 0 || inside == 255) continue;  // the surface misses this cell
          for (int t = 0; t < 6; ++t) {
            static const auto tets = KuhnTetrahedra();
            const auto& tet = tets[t];
            const int pattern = ((inside >> tet[0]) & 1) | (((inside >> tet[1]) & 1) << 1) |
                                (((inside >> tet[2]) & 1) << 2) | (((inside >> tet[3]) & 1) << 3);
            const TetCase& tc = cases[t][pattern];
            if (tc.num_triangles == 0) continue;
            int v[4];
            for (int e = 0; e < tc.num_edges; ++e) v[e] = edge_vertex(cell, tc.edge[e][0], tc.edge[e][1]);
            for (int f = 0; f < tc.num_triangles; ++f)
              slab->faces.push_back({v[tc.triangle[f][0]], v[tc.triangle[f][1]], v[tc.triangle[f][2]]});
          }
        }
      }
    }
  }
}

}  // namespace

TriMesh ExtractIsoSurface(const ScalarGrid& grid, double iso) {
  assert(grid.values.size() == grid.NumSamples() && "ExtractIsoSurface: values/dims mismatch");
  if (grid.dims.minCoeff() < 2) return {};
  const int num_runs = (grid.dims.x() - 1 + kRun - 1) / kRun;
  const std::vector<std::uint8_t> run_flags = ClassifyRuns(grid, iso, num_runs);

  const int num_cells_z = grid.dims.z() - 1;
  std::vector<Slab> slabs(static_cast<std::size_t>((num_cells_z + kSlab - 1) / kSlab));
  tbb::parallel_for(0, static_cast<int>(slabs.size()), [&](int s) {
    slabs[s].k0 = s * kSlab;
    slabs[s].k1 = std::min(num_cells_z, (s + 1) * kSlab);
    ExtractSlab(grid, iso, run_flags, num_runs, &slabs[s]);
  });

  // Weld, in slab order: a slab's vertex is new unless its edge lies in the plane it shares
  // with the previous slab and that slab created it (no other slab can share an edge). New
  // vertices are numbered in slab order then first use within the slab, which is exactly the
  // first-use order of a single sweep over all cells: the output does not depend on kSlab or
  // on the thread count.
  const std::uint64_t plane = static_cast<std::uint64_t>(grid.dims.x()) * grid.dims.y();
  int num_vertices = 0;
  std::size_t num_faces = 0;
  std::vector<std::size_t> face_base(slabs.size());
  for (std::size_t s = 0; s < slabs.size(); ++s) {
    Slab& slab = slabs[s];
    slab.global.resize(slab.keys.size());
    slab.first_new = num_vertices;
    for (std::size_t v = 0; v < slab.keys.size(); ++v) {
      const std::uint64_t key = slab.keys[v];
      const bool on_lower_plane = (key / 8) / plane == static_cast<std::uint64_t>(slab.k0) && (key & 4u) == 0;
      const int previous = (s > 0 && on_lower_plane) ? slabs[s - 1].local_of_key.Find(key) : -1;
      slab.global[v] = previous >= 0 ? slabs[s - 1].global[previous] : num_vertices++;
    }
    face_base[s] = num_faces;
    num_faces += slab.faces.size();
  }

  TriMesh mesh;
  mesh.V.resize(num_vertices, 3);
  mesh.F.resize(static_cast<Eigen::Index>(num_faces), 3);
  tbb::parallel_for(0, static_cast<int>(slabs.size()), [&](int s) {
    const Slab& slab = slabs[s];
    for (std::size_t v = 0; v < slab.keys.size(); ++v) {
      if (slab.global[v] >= slab.first_new) mesh.V.row(slab.global[v]) = slab.positions[v].transpose();
    }
    for (std::size_t f = 0; f < slab.faces.size(); ++f) {
      const Eigen::Index row = static_cast<Eigen::Index>(face_base[s] + f);
      for (int c = 0; c < 3; ++c) mesh.F(row, c) = slab.global[slab.faces[f][c]];
    }
  });
  return mesh;
}

}  // namespace aura
