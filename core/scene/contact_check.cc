#include "core/scene/contact_check.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <limits>

namespace aura::scene {
namespace {

constexpr double kFar = std::numeric_limits<double>::infinity();
constexpr double kBoxMargin = 0.05;

}  // namespace

ContactChecker::ContactChecker(const std::array<RuntimeCharacter, 2>& actors) : actors_(actors) {
  for (int i = 0; i < 2; ++i) {
    posed_[i] = std::make_unique<PosedCharacter>(actors_[i].collision);
    trees_[i] = std::make_unique<TriangleTree>(actors_[i].model->body.skin);
    const int n = static_cast<int>(actors_[i].model->body.skin.V.rows());
    skin_world_[i].resize(n, 3);
    sd_[i].assign(n, kFar);
    closest_[i].resize(n);
  }
}

void ContactChecker::SetPoses(const std::array<Pose, 2>& poses) {
  std::array<Eigen::AlignedBox3d, 2> box;
  for (int i = 0; i < 2; ++i) {
    PoseCharacter(*actors_[i].model, poses[i], posed_[i].get());
    skin_world_[i] = posed_[i]->skin_world();
    trees_[i]->Refit(skin_world_[i]);
    box[i].setEmpty();
    for (int v = 0; v < skin_world_[i].rows(); ++v)
      box[i].extend(skin_world_[i].row(v).transpose());
    box[i].min().array() -= kBoxMargin;
    box[i].max().array() += kBoxMargin;
  }
  for (int i = 0; i < 2; ++i) {
    const TriangleTree& partner = *trees_[1 - i];
    const Eigen::AlignedBox3d& partner_box = box[1 - i];
    const int n = static_cast<int>(skin_world_[i].rows());
    // Chunks of consecutive vertices: each query bounds the next by its closest point.
    tbb::parallel_for(tbb::blocked_range<int>(0, n, 256), [&](const tbb::blocked_range<int>& r) {
      Eigen::Vector3d last_point = Eigen::Vector3d::Zero();
      bool have_last = false;
      for (int v = r.begin(); v < r.end(); ++v) {
        const Eigen::Vector3d p = skin_world_[i].row(v).transpose();
        if (!partner_box.contains(p)) {
          sd_[i][v] = kFar;
          continue;
        }
        // Slack: a bound equal to the true distance may prune the answer itself.
        const double bound =
            have_last ? (p - last_point).norm() * 1.001 + 1e-6 : TriangleTree::kNoBound;
        sd_[i][v] = partner.SignedDistanceOfPosedSkin(p, bound, &closest_[i][v]);
        last_point = closest_[i][v].point;
        have_last = true;
      }
    });
  }
}

FrameContact ContactChecker::Measure(std::span<const ContactRegion> regions) const {
  FrameContact out;
  for (const ContactRegion& region : regions) {
    double best = kFar;
    for (int v : region.vertices) best = std::min(best, std::max(0.0, sd_[region.actor][v]));
    out.region_distance_m.push_back(best);
    out.contact_distance_m = std::max(out.contact_distance_m, best);
  }
  for (int i = 0; i < 2; ++i) {
    for (double d : sd_[i]) out.penetration_m = std::max(out.penetration_m, -d);
  }
  return out;
}

std::vector<Penetration> ContactChecker::Penetrating(int actor, double min_depth_m) const {
  std::vector<Penetration> out;
  for (int v = 0; v < static_cast<int>(sd_[actor].size()); ++v) {
    if (-sd_[actor][v] > min_depth_m) {
      out.push_back({v, -sd_[actor][v], closest_[actor][v].face, closest_[actor][v].barycentric});
    }
  }
  std::sort(out.begin(), out.end(),
            [](const Penetration& a, const Penetration& b) { return a.depth_m > b.depth_m; });
  return out;
}

}  // namespace aura::scene
