#include "core/geometry/aabb_tree.h"

#include <algorithm>
#include <cassert>

namespace aura {

AabbTree::AabbTree(const std::vector<Eigen::AlignedBox3d>& boxes, int leaf_size) {
  assert(leaf_size >= 1 && "AabbTree: leaf_size must be positive");
  const int n = static_cast<int>(boxes.size());
  if (n == 0) return;
  items_.resize(static_cast<std::size_t>(n));
  std::vector<Eigen::Vector3d> centers(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    items_[i] = i;
    centers[i] = boxes[i].center();
  }
  nodes_.reserve(static_cast<std::size_t>(2 * (n / leaf_size + 1)));
  BuildRange(0, n, leaf_size, boxes, centers);
  leaf_boxes_.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) leaf_boxes_[i] = boxes[items_[i]];
}

// Builds the subtree over items_[begin, end) in preorder and returns its node index. The
// split is at the median along the longest axis of the item centres, which bounds the depth
// (what makes the fixed traversal stacks safe) whatever the item distribution.
int AabbTree::BuildRange(int begin, int end, int leaf_size,
                         const std::vector<Eigen::AlignedBox3d>& boxes,
                         const std::vector<Eigen::Vector3d>& centers) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Eigen::AlignedBox3d box, center_box;
  for (int i = begin; i < end; ++i) {
    box.extend(boxes[items_[i]]);
    center_box.extend(centers[items_[i]]);
  }
  nodes_[index].box = box;
  if (end - begin <= leaf_size) {
    nodes_[index].begin = begin;
    nodes_[index].count = end - begin;
    return index;
  }
  int axis = 0;
  center_box.sizes().maxCoeff(&axis);
  const int mid = begin + (end - begin) / 2;
  std::nth_element(items_.begin() + begin, items_.begin() + mid, items_.begin() + end,
                   [&](int a, int b) { return centers[a][axis] < centers[b][axis]; });
  const int left = BuildRange(begin, mid, leaf_size, boxes, centers);
  const int right = BuildRange(mid, end, leaf_size, boxes, centers);
  nodes_[index].left = left;
  nodes_[index].right = right;
  return index;
}

void AabbTree::Refit(const std::vector<Eigen::AlignedBox3d>& boxes) {
  assert(boxes.size() == items_.size() && "AabbTree::Refit: item count changed");
  leaf_boxes_.resize(items_.size());
  for (std::size_t i = 0; i < items_.size(); ++i) leaf_boxes_[i] = boxes[items_[i]];
  RefitNodes();
}

void AabbTree::RefitNodes() {
  RefitFromLeaves([this](int n, Eigen::AlignedBox3d* box) {
    box->setEmpty();
    const Node& leaf = nodes_[n];
    for (int i = leaf.begin; i < leaf.begin + leaf.count; ++i) box->extend(leaf_boxes_[i]);
  });
}

}  // namespace aura
