#include "core/geometry/tet_adjacency.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>

namespace aura {
namespace {

Tetrahedra Rows(std::initializer_list<std::array<int, 4>> rows) {
  Tetrahedra T(static_cast<Eigen::Index>(rows.size()), 4);
  int r = 0;
  for (const auto& row : rows) {
    for (int k = 0; k < 4; ++k) T(r, k) = row[k];
    ++r;
  }
  return T;
}

// The vertices of tet t other than its k-th, sorted: the face opposite vertex k.
std::array<int, 3> Face(const Tetrahedra& T, int t, int k) {
  std::array<int, 3> f;
  for (int i = 0, n = 0; i < 4; ++i) {
    if (i != k) f[n++] = T(t, i);
  }
  std::sort(f.begin(), f.end());
  return f;
}

TEST(TetAdjacencyTest, TwoTetsShareOneFace) {
  const Tetrahedra T = Rows({{0, 1, 2, 3}, {1, 2, 3, 4}});
  const TetNeighbors n = ComputeTetNeighbors(T);
  EXPECT_EQ(n(0, 0), 1);                    // face {1, 2, 3} is opposite vertex 0 of tet 0 ...
  EXPECT_EQ(n(1, 3), 0);                    // ... and opposite vertex 4 (column 3) of tet 1
  EXPECT_EQ((n.array() == -1).count(), 6);  // the other six faces are boundary
}

TEST(TetAdjacencyTest, KuhnCubeLinksEachTetToItsTwoNeighboursAroundTheDiagonal) {
  // The six tets of the unit cube around the diagonal 0-7 (corner c = x + 2y + 4z): each has
  // two faces on the cube's boundary and two around the diagonal, shared with a neighbour.
  const Tetrahedra T =
      Rows({{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7}, {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}});
  const TetNeighbors n = ComputeTetNeighbors(T);
  for (int t = 0; t < 6; ++t) {
    int linked = 0;
    for (int k = 0; k < 4; ++k) {
      const int u = n(t, k);
      if (u < 0) continue;
      ++linked;
      // The link is mutual and across the very same face.
      int back = -1;
      for (int j = 0; j < 4; ++j) {
        if (n(u, j) == t) back = j;
      }
      ASSERT_GE(back, 0) << t << " -> " << u;
      EXPECT_EQ(Face(T, t, k), Face(T, u, back));
    }
    EXPECT_EQ(linked, 2) << t;
    // The boundary faces are those opposite vertex 0 and vertex 7 (columns 0 and 3).
    EXPECT_EQ(n(t, 0), -1);
    EXPECT_EQ(n(t, 3), -1);
  }
}

TEST(TetAdjacencyTest, AFaceOfThreeTetsLinksNone) {
  const Tetrahedra T = Rows({{0, 1, 2, 3}, {0, 1, 2, 4}, {0, 1, 2, 5}});
  const TetNeighbors n = ComputeTetNeighbors(T);
  EXPECT_TRUE((n.array() == -1).all());
}

}  // namespace
}  // namespace aura
