// A bounding-volume hierarchy over axis-aligned boxes: the broad phase shared by the triangle
// tree (closest point, winding number) and the self-intersection finder. It knows boxes and
// item indices only; what an item is belongs to the caller.
#pragma once

#include <Eigen/Geometry>
#include <cassert>
#include <vector>

namespace aura {

class AabbTree {
 public:
  // Leaves hold up to leaf_size items (kLeafSize unless the constructor is told). Median
  // splits keep the depth below log2(#items) + 2, so a traversal stack of kMaxStack nodes
  // cannot overflow for any item count that fits in an int.
  static constexpr int kLeafSize = 4;
  static constexpr int kMaxStack = 96;

  struct Node {
    Eigen::AlignedBox3d box;
    // Internal node: indices of the two children.
    int left = -1, right = -1;
    // Leaf: items()[begin, begin + count). count == 0 marks an internal node.
    int begin = 0, count = 0;
    bool is_leaf() const { return count > 0; }
  };

  AabbTree() = default;
  // boxes[i] bounds item i (any frame; metres in this engine). Empty input gives an empty tree.
  explicit AabbTree(const std::vector<Eigen::AlignedBox3d>& boxes, int leaf_size = kLeafSize);

  // Recomputes every node box from new item boxes (same count and item order as at build),
  // keeping the topology. Cheap (linear), but the tree degrades if items move far.
  void Refit(const std::vector<Eigen::AlignedBox3d>& boxes);

  // The same, with item i's new box written by set_box(i, &box): no intermediate box vector
  // (TriangleTree::Refit computes face boxes straight into the tree).
  template <typename SetBox>
  void RefitInPlace(SetBox&& set_box) {
    leaf_boxes_.resize(items_.size());
    for (int i = 0; i < static_cast<int>(items_.size()); ++i) set_box(items_[i], &leaf_boxes_[i]);
    RefitNodes();
  }

  // Refits the node boxes only, each leaf's set by leaf_box(node_index, &box) (bounding the
  // leaf's items however the caller likes, e.g. from their vertices): for items whose exact
  // test is cheap next to computing and storing a box per item every frame (the posed aura's
  // tets). Item boxes are not updated; query such a tree with ForEachInOverlappingLeaves (and
  // drop the boxes it never reads with DropItemBoxes).
  template <typename LeafBox>
  void RefitFromLeaves(LeafBox&& leaf_box) {
    for (int n = static_cast<int>(nodes_.size()) - 1; n >= 0; --n) {
      Node& node = nodes_[n];
      if (node.is_leaf()) {
        leaf_box(n, &node.box);
      } else {
        node.box = nodes_[node.left].box;
        node.box.extend(nodes_[node.right].box);
      }
    }
  }

  // Calls visit(item) for every item of every leaf whose box overlaps `query` (a superset of
  // ForEachOverlapping's items). No allocation; safe to call concurrently on a const tree.
  template <typename Visit>
  void ForEachInOverlappingLeaves(const Eigen::AlignedBox3d& query, Visit&& visit) const {
    ForEachOverlappingLeaf(query, [&](const Node& leaf) {
      for (int i = leaf.begin; i < leaf.begin + leaf.count; ++i) visit(items_[i]);
    });
  }

  // Frees the item boxes of a tree that is only ever refitted with RefitFromLeaves and queried
  // leaf-wise; ForEachOverlapping is unavailable until Refit or RefitInPlace sets them again.
  void DropItemBoxes() { std::vector<Eigen::AlignedBox3d>().swap(leaf_boxes_); }

  bool empty() const { return nodes_.empty(); }
  // nodes()[0] is the root. Children always have larger indices than their parent.
  const std::vector<Node>& nodes() const { return nodes_; }
  // Item indices in leaf order.
  const std::vector<int>& items() const { return items_; }

  // Calls visit(item) for every item whose box overlaps `query` (closed boxes). No
  // allocation; safe to call concurrently on a const tree.
  template <typename Visit>
  void ForEachOverlapping(const Eigen::AlignedBox3d& query, Visit&& visit) const {
    assert(leaf_boxes_.size() == items_.size() && "AabbTree: item boxes were dropped");
    ForEachOverlappingLeaf(query, [&](const Node& leaf) {
      for (int i = leaf.begin; i < leaf.begin + leaf.count; ++i) {
        if (leaf_boxes_[i].intersects(query)) visit(items_[i]);
      }
    });
  }

  // Calls visit_leaf(node) for every leaf whose box overlaps `query`.
  template <typename VisitLeaf>
  void ForEachOverlappingLeaf(const Eigen::AlignedBox3d& query, VisitLeaf&& visit_leaf) const {
    if (nodes_.empty()) return;
    int stack[kMaxStack];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& node = nodes_[stack[--top]];
      if (!node.box.intersects(query)) continue;
      if (node.is_leaf()) {
        visit_leaf(node);
      } else {
        stack[top++] = node.left;
        stack[top++] = node.right;
      }
    }
  }

 private:
  int BuildRange(int begin, int end, int leaf_size, const std::vector<Eigen::AlignedBox3d>& boxes,
                 const std::vector<Eigen::Vector3d>& centers);
  void RefitNodes();

  std::vector<Node> nodes_;
  std::vector<int> items_;
  // Item boxes in leaf order (leaf_boxes_[i] bounds items_[i]): a refit and a leaf scan read
  // them sequentially rather than scattered over the item order.
  std::vector<Eigen::AlignedBox3d> leaf_boxes_;
};

}  // namespace aura
