#include "core/collision/broad_phase.h"

#include <algorithm>
#include <cmath>

namespace aura {

Capsule CapsuleAroundCylinder(const BoneCylinder& c, const JointTransforms& joints) {
  const Eigen::Matrix3d& world_from_bone = joints.world_rotation[c.joint];
  const Eigen::Vector3d& origin = joints.world_position[c.joint];
  // Guard an inverted extent so the segment never runs backwards.
  const double hi = std::max(c.min_t_m, c.max_t_m);
  Capsule out;
  out.p0 = origin + world_from_bone * (c.axis_origin_bone + c.min_t_m * c.axis_dir_bone);
  out.p1 = origin + world_from_bone * (c.axis_origin_bone + hi * c.axis_dir_bone);
  out.radius_m = std::max(0.0, c.radius_m);
  return out;
}

double SegmentSegmentDistance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                              const Eigen::Vector3d& q0, const Eigen::Vector3d& q1) {
  // Closest points p0 + s d1 and q0 + t d2 with s, t in [0, 1].
  const Eigen::Vector3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  // Below this squared length (m^2) a segment is treated as a point: avoids dividing by ~0.
  constexpr double kPointSq = 1e-24;
  double s = 0, t = 0;
  if (a <= kPointSq && e <= kPointSq) return r.norm();
  if (a <= kPointSq) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= kPointSq) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2);
      const double denom = a * e - b * b;  // >= 0; 0 for parallel segments
      // Parallel: any s works; 0 is then corrected by the clamping of t below.
      s = denom > 0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return ((p0 + s * d1) - (q0 + t * d2)).norm();
}

bool CapsulesOverlap(const Capsule& a, const Capsule& b) {
  return SegmentSegmentDistance(a.p0, a.p1, b.p0, b.p1) <= a.radius_m + b.radius_m;
}

void BroadPhase(const PartCylinders& skin_owner, const JointTransforms& skin_owner_joints,
                const PartCylinders& aura_owner, const JointTransforms& aura_owner_joints,
                PartPairs* out) {
  std::array<Capsule, kNumBodyParts> outer;
  for (int j = 0; j < kNumBodyParts; ++j) {
    outer[j] = CapsuleAroundCylinder(aura_owner.outer[j], aura_owner_joints);
  }
  out->count = 0;
  out->aura_parts_of.fill(0);
  for (int i = 0; i < kNumBodyParts; ++i) {
    if (IsEmptyCylinder(skin_owner.inner[i])) continue;
    const Capsule inner = CapsuleAroundCylinder(skin_owner.inner[i], skin_owner_joints);
    for (int j = 0; j < kNumBodyParts; ++j) {
      if (IsEmptyCylinder(aura_owner.outer[j]) || !CapsulesOverlap(inner, outer[j])) continue;
      out->pairs[out->count++] = {i, j};
      out->aura_parts_of[i] |= static_cast<uint16_t>(1u << j);
    }
  }
}

}  // namespace aura
