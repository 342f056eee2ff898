#include "core/geometry/tet_adjacency.h"

#include <algorithm>
#include <array>
#include <vector>

namespace aura {

TetNeighbors ComputeTetNeighbors(const Tetrahedra& T) {
  // Every (face, tet, k) once, sorted by face: the copies of a face end up side by side.
  struct FaceUse {
    std::array<int, 3> face;
    int tet;
    int k;
  };
  std::vector<FaceUse> uses;
  uses.reserve(static_cast<std::size_t>(T.rows()) * 4);
  for (int t = 0; t < T.rows(); ++t) {
    for (int k = 0; k < 4; ++k) {
      std::array<int, 3> f;
      for (int i = 0, n = 0; i < 4; ++i) {
        if (i != k) f[n++] = T(t, i);
      }
      std::sort(f.begin(), f.end());
      uses.push_back({f, t, k});
    }
  }
  std::sort(uses.begin(), uses.end(),
            [](const FaceUse& a, const FaceUse& b) { return a.face < b.face; });

  TetNeighbors out = TetNeighbors::Constant(T.rows(), 4, -1);
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i + 1;
    while (j < uses.size() && uses[j].face == uses[i].face) ++j;
    if (j - i == 2) {
      out(uses[i].tet, uses[i].k) = uses[i + 1].tet;
      out(uses[i + 1].tet, uses[i + 1].k) = uses[i].tet;
    }
    i = j;
  }
  return out;
}

}  // namespace aura
