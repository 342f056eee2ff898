#include "core/metrics/posed_skin.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <cassert>
#include <cmath>

#include "core/geometry/mesh_topology.h"

namespace aura::metrics {
namespace {

Eigen::AlignedBox3d BoundingBox(const Vertices& V) {
  Eigen::AlignedBox3d box;
  if (V.rows() == 0) return box;  // empty box
  box.min() = V.colwise().minCoeff().transpose();
  box.max() = V.colwise().maxCoeff().transpose();
  return box;
}

bool IsClosedOutward(const TriMesh& mesh) {
  return AnalyzeTopology(mesh).closed_manifold() && EnclosedVolume(mesh) > 0.0;
}

// Blocks of consecutive vertices: big enough that the coherent bound pays off and task
// overhead is negligible, small enough that two cores balance a skin of a few thousand
// vertices whose in-box vertices cluster in one region.
constexpr std::size_t kGrain = 256;

}  // namespace

PosedSkin::PosedSkin(const TriMesh& rest_skin)
    : tree_(rest_skin), posed_(rest_skin.V), box_(BoundingBox(rest_skin.V)) {
  assert(IsClosedOutward(rest_skin) && "PosedSkin: the skin must be a closed outward 2-manifold");
  (void)IsClosedOutward;  // only used by the assert
}

void PosedSkin::Update(const Vertices& posed) {
  assert(posed.rows() == posed_.rows() && "PosedSkin::Update: vertex count changed");
  posed_ = posed;  // same size: copies into the existing storage
  box_ = BoundingBox(posed_);
  stale_ = true;
}

void PosedSkin::RefitTree() {
  if (!stale_) return;
  tree_.Refit(posed_);
  stale_ = false;
}

const TriangleTree& PosedSkin::tree() const {
  assert(!stale_ && "PosedSkin::tree: call RefitTree after Update");
  return tree_;
}

bool PosedSkin::AnyWithin(const Vertices& points, double margin) const {
  Eigen::AlignedBox3d reach = box_;
  reach.min().array() -= margin;
  reach.max().array() += margin;
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    if (reach.contains(points.row(i).transpose())) return true;
  }
  return false;
}

void SignedDistancesNear(const Vertices& points, const PosedSkin& partner, double margin,
                         std::vector<double>* out) {
  const std::size_t n = static_cast<std::size_t>(points.rows());
  if (out->size() != n) out->resize(n);
  if (partner.tree_stale()) {
    // Legal only when nothing needs the tree: then every point is far.
    assert(!partner.AnyWithin(points, margin) && "SignedDistancesNear: partner tree is stale");
    std::fill(out->begin(), out->end(), kFar);
    return;
  }
  Eigen::AlignedBox3d reach = partner.box();
  reach.min().array() -= margin;
  reach.max().array() += margin;
  const TriangleTree& tree = partner.tree();
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, n, kGrain),
      [&](const tbb::blocked_range<std::size_t>& range) {
        bool have_previous = false;
        Eigen::Vector3d previous_closest = Eigen::Vector3d::Zero();
        ClosestPointResult closest;
        for (std::size_t i = range.begin(); i != range.end(); ++i) {
          const Eigen::Vector3d p = points.row(static_cast<Eigen::Index>(i)).transpose();
          if (!reach.contains(p)) {
            (*out)[i] = kFar;
            continue;
          }
          // |p - previous closest point| bounds the true distance from above (that point is on
          // the surface); the relative slack absorbs rounding so the bound is never below it.
          const double bound = have_previous ? (p - previous_closest).norm() * (1.0 + 1e-9) + 1e-12
                                             : TriangleTree::kNoBound;
          const double d = tree.SignedDistanceOfPosedSkin(p, bound, &closest);
          previous_closest = closest.point;
          have_previous = true;
          (*out)[i] = std::abs(d) <= margin || d < 0.0 ? d : kFar;
        }
      });
}

void ComputePairDistances(PosedSkin* a, PosedSkin* b, double margin, PairDistances* out) {
  out->margin = margin;
  const bool refit_a = a->tree_stale() && a->AnyWithin(b->vertices(), margin);
  const bool refit_b = b->tree_stale() && b->AnyWithin(a->vertices(), margin);
  if (refit_a && refit_b) {
    tbb::parallel_invoke([a] { a->RefitTree(); }, [b] { b->RefitTree(); });
  } else if (refit_a) {
    a->RefitTree();
  } else if (refit_b) {
    b->RefitTree();
  }
  SignedDistancesNear(a->vertices(), *b, margin, &out->a_to_b);
  SignedDistancesNear(b->vertices(), *a, margin, &out->b_to_a);
}

}  // namespace aura::metrics
