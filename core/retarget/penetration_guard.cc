#include "core/retarget/penetration_guard.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <limits>

#include "core/aura/skin_face_tets.h"
#include "core/skinning/linear_blend.h"

namespace aura {
namespace {

constexpr double kOutside = std::numeric_limits<double>::infinity();
// Vertices farther than this from the partner's skin are not looked at: deeper penetration
// than this does not arise from a warm-started solve, and the bound prunes the tree walk.
constexpr double kSearchM = 0.08;

}  // namespace

PenetrationGuard::PenetrationGuard(const std::array<RuntimeCharacter, 2>& targets,
                                   const SessionOptions& options)
    : targets_(targets),
      tolerance_m_(options.penetration_tolerance_m),
      lift_m_(options.guard_lift_m),
      max_per_target_(options.guard_max_per_target),
      trees_{*targets[0].collision->rest_skin_tree, *targets[1].collision->rest_skin_tree} {
  for (int i = 0; i < 2; ++i) {
    const int n = static_cast<int>(targets_[i].model->body.skin.V.rows());
    skin_[i].resize(n, 3);
    depth_m_[i].assign(n, kOutside);
    closest_[i].resize(n);
  }
  inside_.reserve(std::max(skin_[0].rows(), skin_[1].rows()));
}

int PenetrationGuard::Find(const std::array<SkinningTransforms, 2>& world_from_rest, double weight,
                           std::vector<ik::InteractionConstraint>* out) {
  std::array<Eigen::AlignedBox3d, 2> box;
  for (int i = 0; i < 2; ++i) {
    const Body& body = targets_[i].model->body;
    SkinVertices(body.weights, world_from_rest[i], body.skin.V, &skin_[i]);
    const std::vector<uint8_t>& vertex_part = targets_[i].model->aura.vertex_part;
    box[i].setEmpty();
    for (auto& b : part_box_[i]) b.setEmpty();
    for (Eigen::Index v = 0; v < skin_[i].rows(); ++v) {
      part_box_[i][vertex_part[v]].extend(skin_[i].row(v).transpose());
    }
    for (const auto& b : part_box_[i]) box[i].extend(b);
  }
  max_depth_m_ = 0;
  // Apart: nothing of one is inside the other's box, so nothing is inside the other.
  if (!box[0].intersects(box[1])) return 0;
  tbb::parallel_for(0, 2, [&](int i) { trees_[i].Refit(skin_[i]); });

  int found = 0;
  for (int i = 0; i < 2; ++i) {
    const TriangleTree& partner = trees_[1 - i];
    // A point inside the partner is inside one of its parts' boxes (each part's skin
    // encloses its share of the body), far tighter than the whole body's box.
    int num_boxes = 0;
    std::array<Eigen::AlignedBox3d, kNumBodyParts> near;
    for (const auto& b : part_box_[1 - i]) {
      if (!b.isEmpty() && b.intersects(box[i])) near[num_boxes++] = b;
    }
    const auto in_partner_box = [&](const Eigen::Vector3d& p) {
      for (int k = 0; k < num_boxes; ++k) {
        if (near[k].contains(p)) return true;
      }
      return false;
    };
    std::vector<double>& depth = depth_m_[i];
    std::vector<ClosestPointResult>& closest = closest_[i];
    const Vertices& partner_skin = skin_[1 - i];
    const Triangles& partner_faces = targets_[1 - i].model->body.skin.F;
    // Each query is bounded by the distance to the vertex's closest partner point of the
    // previous frame, at its new place (the poses move little between frames), or else to the
    // previous vertex's (consecutive vertices are nearby on a skin): a tight bound prunes
    // nearly all of the tree walk.
    const int n = static_cast<int>(skin_[i].rows());
    tbb::parallel_for(tbb::blocked_range<int>(0, n, 256), [&](const tbb::blocked_range<int>& r) {
      Eigen::Vector3d last_point = Eigen::Vector3d::Zero();
      bool have_last = false;
      for (int v = r.begin(); v < r.end(); ++v) {
        depth[v] = kOutside;
        ClosestPointResult& c = closest[v];
        const Eigen::Vector3d p = skin_[i].row(v).transpose();
        if (!in_partner_box(p)) {
          c.face = -1;
          have_last = false;
          continue;
        }
        double bound = kSearchM;
        if (c.face >= 0) {
          Eigen::Vector3d q = Eigen::Vector3d::Zero();
          for (int k = 0; k < 3; ++k)
            q += c.barycentric[k] * partner_skin.row(partner_faces(c.face, k)).transpose();
          bound = std::min(bound, (p - q).norm());
        }
        if (have_last) bound = std::min(bound, (p - last_point).norm());
        // Slack: a bound equal to the true distance may prune the answer itself.
        bound = bound * 1.001 + 1e-6;
        double sd = 0;
        if (!partner.SignedDistanceWithin(p, bound, &sd, &c)) {
          c.face = -1;
          have_last = false;
          continue;
        }
        last_point = c.point;
        have_last = true;
        if (sd < -tolerance_m_) depth[v] = -sd;
      }
    });
    inside_.clear();
    for (int v = 0; v < n; ++v) {
      if (depth[v] != kOutside) inside_.push_back(v);
    }
    if (static_cast<int>(inside_.size()) > max_per_target_) {
      std::nth_element(inside_.begin(), inside_.begin() + max_per_target_, inside_.end(),
                       [&](int a, int b) { return depth[a] > depth[b]; });
      inside_.resize(max_per_target_);
    }
    const AuraMesh& partner_aura = targets_[1 - i].model->aura;
    const std::vector<SkinFaceTet>& face_tets = targets_[1 - i].collision->skin_face_tets;
    const int before = static_cast<int>(out->size());
    for (int v : inside_) {
      max_depth_m_ = std::max(max_depth_m_, depth[v]);
      const int face = closest[v].face;
      if (face_tets[face].tet < 0) continue;  // a pruned gap: no aura point to name
      const AuraPoint p =
          AuraPointOnSkinFace(partner_aura, face_tets[face], closest[v].barycentric, lift_m_);
      // Zero for a collapsed face: that constraint is the two-sided one.
      out->push_back(
          ik::InteractionConstraint{i, v, p.tet, p.barycentric, weight, partner.FaceNormal(face)});
    }
    found += static_cast<int>(out->size()) - before;
  }
  return found;
}

}  // namespace aura
