#include "core/geometry/aabb_tree.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

namespace aura {
namespace {

using Box = Eigen::AlignedBox3d;

// Unit cubes at the points of a 10 x 10 x 10 grid of spacing 2 (gaps of 1 between them).
std::vector<Box> GridCubes(const Eigen::Vector3d& offset = Eigen::Vector3d::Zero()) {
  std::vector<Box> boxes;
  for (int x = 0; x < 10; ++x)
    for (int y = 0; y < 10; ++y)
      for (int z = 0; z < 10; ++z) {
        const Eigen::Vector3d lo = 2.0 * Eigen::Vector3d(x, y, z) + offset;
        boxes.emplace_back(lo, lo + Eigen::Vector3d::Ones());
      }
  return boxes;
}

std::vector<int> Overlapping(const AabbTree& tree, const Box& q) {
  std::vector<int> out;
  tree.ForEachOverlapping(q, [&](int i) { out.push_back(i); });
  std::sort(out.begin(), out.end());
  return out;
}

TEST(AabbTreeTest, OverlapQueriesFindExactlyTheOverlappingItemsForAnyLeafSize) {
  const std::vector<Box> boxes = GridCubes();
  for (int leaf_size : {1, 4, 8, 16}) {
    const AabbTree tree(boxes, leaf_size);
    for (const AabbTree::Node& node : tree.nodes())
      if (node.is_leaf()) {
        EXPECT_LE(node.count, leaf_size);
      }
    // A point in the gap between cubes touches none, a point in cube (3, 4, 5) only it, and a
    // box spanning the gap around (1.5, 1.5, 1.5) the eight cubes at its corners.
    EXPECT_TRUE(Overlapping(tree, Box(Eigen::Vector3d(1.5, 1.5, 1.5), Eigen::Vector3d(1.5, 1.5, 1.5))).empty());
    const Eigen::Vector3d inside(6.5, 8.5, 10.5);
    EXPECT_EQ(Overlapping(tree, Box(inside, inside)), std::vector<int>{345}) << leaf_size;
    const std::vector<int> eight = Overlapping(tree, Box(Eigen::Vector3d(0.5, 0.5, 0.5), Eigen::Vector3d(2.5, 2.5, 2.5)));
    EXPECT_EQ(eight, (std::vector<int>{0, 1, 10, 11, 100, 101, 110, 111})) << leaf_size;
  }
}

// RefitFromLeaves with leaf boxes made from the new item boxes gives the same node boxes as a
// full refit; ForEachInOverlappingLeaves then returns a superset of the exact answer, made of
// whole leaves.
TEST(AabbTreeTest, LeafRefitMatchesAFullRefitAndLeafQueriesCoverTheExactOnes) {
  const std::vector<Box> rest = GridCubes();
  const std::vector<Box> moved = GridCubes(Eigen::Vector3d(0.25, -0.5, 3.0));
  AabbTree full(rest, 8), leaves(rest, 8);
  full.Refit(moved);
  leaves.RefitFromLeaves([&](int node, Box* box) {
    const AabbTree::Node& n = leaves.nodes()[node];
    box->setEmpty();
    for (int i = n.begin; i < n.begin + n.count; ++i) box->extend(moved[leaves.items()[i]]);
  });
  ASSERT_EQ(full.nodes().size(), leaves.nodes().size());
  for (size_t n = 0; n < full.nodes().size(); ++n)
    EXPECT_TRUE(full.nodes()[n].box.isApprox(leaves.nodes()[n].box)) << "node " << n;
  EXPECT_TRUE(leaves.nodes()[0].box.isApprox(
      Box(Eigen::Vector3d(0.25, -0.5, 3.0), Eigen::Vector3d(19.25, 18.5, 22.0))));

  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 23.0);
  for (int q = 0; q < 200; ++q) {
    const Eigen::Vector3d c(u(rng), u(rng), u(rng));
    const Box query(c, c + Eigen::Vector3d::Constant(0.7));
    std::set<int> exact, leafwise;
    full.ForEachOverlapping(query, [&](int i) { exact.insert(i); });
    leaves.ForEachInOverlappingLeaves(query, [&](int i) { leafwise.insert(i); });
    for (int i : exact) {
      EXPECT_TRUE(leafwise.count(i)) << "item " << i << " missing, query " << q;
    }
    for (int i : exact) EXPECT_TRUE(moved[i].intersects(query));
    // Nothing beyond whole leaves whose box meets the query.
    size_t in_leaves = 0;
    for (const AabbTree::Node& n : leaves.nodes())
      if (n.is_leaf() && n.box.intersects(query)) in_leaves += n.count;
    EXPECT_EQ(leafwise.size(), in_leaves);
  }
}

}  // namespace
}  // namespace aura
