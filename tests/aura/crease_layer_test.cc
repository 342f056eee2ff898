#include "core/aura/crease_layer.h"

#include <gtest/gtest.h>

#include <set>

#include "core/aura/aura_mesh.h"
#include "core/geometry/tetrahedron.h"
#include "tests/aura/test_shapes.h"

namespace aura {
namespace {

double TotalVolume(const Vertices& V, const Tetrahedra& T) {
  double vol = 0;
  for (int t = 0; t < T.rows(); ++t)
    vol += SignedVolume(V.row(T(t, 0)), V.row(T(t, 1)), V.row(T(t, 2)), V.row(T(t, 3)));
  return vol;
}

double BoundaryArea(const Vertices& V, const Triangles& F) {
  double area = 0;
  for (int f = 0; f < F.rows(); ++f)
    area += 0.5 * (V.row(F(f, 1)) - V.row(F(f, 0))).cross(V.row(F(f, 2)) - V.row(F(f, 0))).norm();
  return area;
}

// Two unit-ish spheres 4 cm apart along X: a crease of known width.
TriMesh TwoSpheres(double radius, double gap) {
  const TriMesh a = testing::Icosphere(radius, 3, Eigen::Vector3d(-radius - gap / 2, 0, 0));
  const TriMesh b = testing::Icosphere(radius, 3, Eigen::Vector3d(radius + gap / 2, 0, 0));
  TriMesh m;
  m.V.resize(a.V.rows() + b.V.rows(), 3);
  m.V << a.V, b.V;
  m.F.resize(a.F.rows() + b.F.rows(), 3);
  m.F << a.F, (b.F.array() + static_cast<int>(a.V.rows())).matrix();
  return m;
}

TEST(CreaseLayer, AllSkinTetsAreThoseWithoutAFreeVertex) {
  Tetrahedra T(3, 4);
  T << 0, 1, 2, 3, 0, 1, 2, 4, 4, 5, 6, 1;
  EXPECT_EQ(AllSkinTets(T, 4), std::vector<int>{0});
  EXPECT_EQ(AllSkinTets(T, 7).size(), 3u);
}

TEST(CreaseLayer, RayGapIsTheDistanceAcrossTheCrease) {
  const TriMesh m = TwoSpheres(0.1, 0.04);
  const TriangleTree tree(m);
  // From the right-most point of the left sphere toward +X: 4 cm to the right sphere (the
  // icosphere's vertex lies on the sphere, its facets a little inside, so allow 2 mm).
  const Eigen::Vector3d x(-0.02, 0, 0);
  EXPECT_NEAR(RayGapToSkin(tree, x, Eigen::Vector3d::UnitX(), 0.15), 0.04, 0.002);
  // Away from the other sphere: nothing within reach.
  EXPECT_EQ(RayGapToSkin(tree, Eigen::Vector3d(-0.22, 0, 0), -Eigen::Vector3d::UnitX(), 0.15),
            std::numeric_limits<double>::infinity());
}

TEST(CreaseLayer, PointsSitInTheCreaseOffBothSheetsAndApart) {
  const double gap = 0.012;
  const TriMesh m = TwoSpheres(0.1, gap);
  const TriangleTree tree(m);
  std::vector<int> verts;
  for (int v = 0; v < m.V.rows(); ++v)
    if (std::abs(m.V(v, 0)) < 0.03) verts.push_back(v);  // both sheets facing each other
  const CreaseLayerOptions o;
  const std::vector<Eigen::Vector3d> pts = CreaseLayerPoints(m, tree, verts, o);
  ASSERT_GT(pts.size(), 2u);
  int near_axis = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    const double d = tree.SignedDistance(pts[i]);
    EXPECT_GT(d, 0) << i;
    // Height <= 0.4 of the gap (plus the facets' sag) on the axis, where the gap is known.
    if (std::abs(pts[i].y()) < 0.003 && std::abs(pts[i].z()) < 0.003) {
      ++near_axis;
      EXPECT_LT(std::abs(pts[i].x()), gap / 2) << i;
      EXPECT_GT(std::abs(pts[i].x()), 0.05 * gap) << i << ": points of the two sheets meet";
    }
    for (size_t j = 0; j < i; ++j) EXPECT_GT((pts[i] - pts[j]).norm(), 1e-4);
  }
  EXPECT_GT(near_axis, 0);
}

TEST(CreaseLayer, TwoThreeFlipReplacesAnAllSkinTetByTetsAroundAFreeVertex) {
  // a, b, c in z = 0, skin vertex d below, free vertex e above.
  Vertices V(5, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0.3, 0.3, -0.5, 0.3, 0.3, 0.6;
  Tetrahedra T(2, 4);
  T << 0, 2, 1, 3,  // (a, c, b, d): positive with d below
      0, 1, 2, 4;   // (a, b, c, e)
  ASSERT_GT(MinSignedVolume(V, T), 0);
  const Triangles before = BoundaryFaces(T);
  const FlipReport rep = FlipOutAllSkinTets(V, 4, 1e-12, 1.0, &T);
  EXPECT_EQ(rep.flips, 1);
  EXPECT_EQ(rep.remaining, 0);
  ASSERT_EQ(T.rows(), 3);
  EXPECT_TRUE(AllSkinTets(T, 4).empty());
  EXPECT_GT(MinSignedVolume(V, T), 0);
  double vol = 0;
  for (int t = 0; t < 3; ++t)
    vol += SignedVolume(V.row(T(t, 0)), V.row(T(t, 1)), V.row(T(t, 2)), V.row(T(t, 3)));
  EXPECT_NEAR(vol, (0.5 + 0.6) / 6, 1e-12);
  // Same boundary (as a set of oriented faces).
  auto canon = [](Triangles F) {
    std::vector<std::array<int, 3>> out;
    for (int f = 0; f < F.rows(); ++f) {
      std::array<int, 3> r = {F(f, 0), F(f, 1), F(f, 2)};
      std::rotate(r.begin(), std::min_element(r.begin(), r.end()), r.end());
      out.push_back(r);
    }
    std::sort(out.begin(), out.end());
    return out;
  };
  EXPECT_EQ(canon(BoundaryFaces(T)), canon(before));
}

TEST(CreaseLayer, NoFlipWhenTheEdgeMissesTheSharedFace) {
  Vertices V(5, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0.3, 0.3, -0.5, 2, 2, 0.6;  // e far outside abc
  Tetrahedra T(2, 4);
  T << 0, 2, 1, 3, 0, 1, 2, 4;
  const FlipReport rep = FlipOutAllSkinTets(V, 4, 1e-12, 1.0, &T);
  EXPECT_EQ(rep.flips, 0);
  EXPECT_EQ(rep.remaining, 1);
  EXPECT_EQ(T.rows(), 2);
}

// Edges of T between two skin vertices that are not skin edges.
int CountChords(const Tetrahedra& T, const Triangles& skin_faces, int ns) {
  std::set<std::pair<int, int>> skin_edges, chords;
  for (int f = 0; f < skin_faces.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = skin_faces(f, k), b = skin_faces(f, (k + 1) % 3);
      skin_edges.insert({std::min(a, b), std::max(a, b)});
    }
  for (int t = 0; t < T.rows(); ++t)
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        const std::pair<int, int> e{std::min(T(t, i), T(t, j)), std::max(T(t, i), T(t, j))};
        if (e.second < ns && !skin_edges.count(e)) chords.insert(e);
      }
  return static_cast<int>(chords.size());
}

TEST(CreaseLayer, SplittingChordsLeavesEveryTetsSkinVerticesOnOneSkinFace) {
  // Sheet 1: skin face (0, 1, 2) in z = 0. Sheet 2: skin face (3, 4, 5) at z = 0.4, a gap away.
  // One tet bridges the gap with three skin vertices of sheet 1 and one of sheet 2, a second
  // one holds a free vertex (6) too.
  Vertices V(7, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0,                   // sheet 1
      0.3, 0.3, 0.4, 1.3, 0.3, 0.4, 0.3, 1.3, 0.4,  // sheet 2
      0.6, -0.4, 0.2;                               // free
  Triangles skin(2, 3);
  skin << 0, 1, 2, 3, 5, 4;
  Tetrahedra T(2, 4);
  T << 0, 1, 2, 3,  // chords 0-3, 1-3, 2-3
      0, 3, 1, 6;   // shares chords 0-3 and 1-3
  for (int t = 0; t < 2; ++t)
    if (SignedVolume(V.row(T(t, 0)), V.row(T(t, 1)), V.row(T(t, 2)), V.row(T(t, 3))) < 0)
      std::swap(T(t, 2), T(t, 3));
  const double volume = TotalVolume(V, T);
  const Triangles boundary = BoundaryFaces(T);
  ASSERT_EQ(CountChords(T, skin, 6), 3);

  EXPECT_EQ(SplitSkinChords(skin, 6, &V, &T), 3);
  EXPECT_EQ(V.rows(), 10);  // one free vertex per chord
  EXPECT_EQ(CountChords(T, skin, 6), 0);
  EXPECT_GT(MinSignedVolume(V, T), 0);
  EXPECT_NEAR(TotalVolume(V, T), volume, 1e-12);
  // The split points lie on their chords, strictly inside.
  for (int v = 7; v < 10; ++v) {
    EXPECT_GT(V(v, 2), 0);
    EXPECT_LT(V(v, 2), 0.4);
  }
  // Every tet's skin vertices now lie on one skin face; the boundary is the same surface (its
  // faces on the chords are split with them, so compare areas).
  for (int t = 0; t < T.rows(); ++t) {
    std::set<int> sheet;
    for (int k = 0; k < 4; ++k)
      if (T(t, k) < 6) sheet.insert(T(t, k) < 3 ? 1 : 2);
    EXPECT_LE(sheet.size(), 1u) << "tet " << t;
  }
  EXPECT_NEAR(BoundaryArea(V, BoundaryFaces(T)), BoundaryArea(V, boundary), 1e-12);
  // Nothing left to split.
  EXPECT_EQ(SplitSkinChords(skin, 6, &V, &T), 0);
}

}  // namespace
}  // namespace aura
