#include "core/geometry/self_intersection.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <atomic>

#include "core/geometry/aabb_tree.h"
#include "core/geometry/triangle_intersection.h"

namespace aura {
namespace {

// Relative to the bounding-box diagonal: far above double rounding of metre-scale
// coordinates (~1e-16 relative), far below any feature a character mesh has.
constexpr double kRelativeEps = 1e-9;

class PairTester {
 public:
  PairTester(const TriMesh& mesh, double eps) : V_(mesh.V), F_(mesh.F), eps_(eps) {}

  bool Intersect(int i, int j) const {
    int shared_i[3], shared_j[3];
    int num_shared = 0;
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) {
        if (F_(i, a) == F_(j, b)) {
          shared_i[num_shared] = a;
          shared_j[num_shared] = b;
          ++num_shared;
        }
      }
    }
    switch (num_shared) {
      case 0:
        return TrianglesIntersect(P(i, 0), P(i, 1), P(i, 2), P(j, 0), P(j, 1), P(j, 2), eps_);
      case 1: {
        // The intersection of two triangles sharing vertex s is convex and contains s; if it
        // holds any other point it reaches the edge opposite s in one of them.
        const int si = shared_i[0], sj = shared_j[0];
        return SegmentIntersectsTriangle(P(i, (si + 1) % 3), P(i, (si + 2) % 3), P(j, 0),
                                         P(j, 1), P(j, 2), eps_) ||
               SegmentIntersectsTriangle(P(j, (sj + 1) % 3), P(j, (sj + 2) % 3), P(i, 0),
                                         P(i, 1), P(i, 2), eps_);
      }
      case 2: {
        const int ai = 3 - shared_i[0] - shared_i[1], bj = 3 - shared_j[0] - shared_j[1];
        return Folded(P(i, shared_i[0]), P(i, shared_i[1]), P(i, ai), P(j, bj));
      }
      default:
        return true;
    }
  }

 private:
  Eigen::Vector3d P(int f, int corner) const { return V_.row(F_(f, corner)).transpose(); }

  // Triangles (u, v, a) and (u, v, b): folded if b lies within eps of the first plane, on the
  // same side of the line u-v as a.
  bool Folded(const Eigen::Vector3d& u, const Eigen::Vector3d& v, const Eigen::Vector3d& a,
              const Eigen::Vector3d& b) const {
    const Eigen::Vector3d n = (v - u).cross(a - u);
    const double n_len = n.norm();
    if (!(n_len > 0)) return false;
    if (std::abs(n.dot(b - u)) > eps_ * n_len) return false;
    const Eigen::Vector3d side = n.cross(v - u);  // in-plane, perpendicular to u-v
    const double side_len = side.norm();
    const double sa = side.dot(a - u), sb = side.dot(b - u);
    return (sa > 0) == (sb > 0) && std::abs(sb) > eps_ * side_len;
  }

  const Vertices& V_;
  const Triangles& F_;
  const double eps_;
};

}  // namespace

std::vector<std::pair<int, int>> FindSelfIntersections(const TriMesh& mesh, int max_pairs) {
  const int num_faces = static_cast<int>(mesh.F.rows());
  if (num_faces < 2 || max_pairs <= 0) return {};
  Eigen::AlignedBox3d all;
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) all.extend(mesh.V.row(v).transpose());
  const double eps = kRelativeEps * std::max(all.diagonal().norm(), 1e-300);

  // Boxes grown by eps so that contacts within eps reach the narrow phase.
  std::vector<Eigen::AlignedBox3d> boxes(static_cast<std::size_t>(num_faces));
  const Eigen::Vector3d grow = Eigen::Vector3d::Constant(eps);
  for (int f = 0; f < num_faces; ++f) {
    Eigen::AlignedBox3d& box = boxes[f];
    for (int c = 0; c < 3; ++c) box.extend(mesh.V.row(mesh.F(f, c)).transpose());
    box = Eigen::AlignedBox3d(box.min() - grow, box.max() + grow);
  }
  const AabbTree tree(boxes);
  const PairTester tester(mesh, eps);

  tbb::enumerable_thread_specific<std::vector<std::pair<int, int>>> found;
  std::atomic<int> num_found{0};
  tbb::parallel_for(tbb::blocked_range<int>(0, num_faces), [&](const tbb::blocked_range<int>& r) {
    auto& local = found.local();
    for (int i = r.begin(); i != r.end(); ++i) {
      if (num_found.load(std::memory_order_relaxed) >= max_pairs) return;
      tree.ForEachOverlapping(boxes[i], [&](int j) {
        if (j > i && tester.Intersect(i, j)) {
          local.emplace_back(i, j);
          num_found.fetch_add(1, std::memory_order_relaxed);
        }
      });
    }
  });
  std::vector<std::pair<int, int>> pairs;
  for (const auto& local : found) pairs.insert(pairs.end(), local.begin(), local.end());
  std::sort(pairs.begin(), pairs.end());
  if (static_cast<int>(pairs.size()) > max_pairs) pairs.resize(static_cast<std::size_t>(max_pairs));
  return pairs;
}

}  // namespace aura
