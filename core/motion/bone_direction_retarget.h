// Source motion (BVH) -> canonical poses, by bone directions (not by copying rotations).
//
// Source and target rest poses differ (T-pose vs A-pose, other bone axes and proportions), so a
// source joint's rotation means nothing to the canonical skeleton by itself. What carries over
// is where each bone points. For each mapped canonical joint j ("aimed" joints):
//   d_c   canonical rest direction of j's bone: rest(k) - rest(j), k the first mapped joint down
//         j's primary chain (spine, limb, middle finger; see .cc), from the TARGET skeleton;
//   d_s0  the source bone's rest direction, s(k) - s(j), from the BVH rest pose (or j's End
//         Site when no canonical descendant is mapped but the chain continues);
//   A_j   = minimal rotation taking d_c onto d_s0 (the rest alignment, computed once);
//   Q_j   = world rotation of the source joint at frame t relative to its rest frame (BVH rest
//         frames are the world axes, so Q_j is its world rotation);
//   d_s   = the source bone's world direction at frame t (source FK, so unmapped source
//         joints in between, e.g. CMU LowerBack, count);
//   W_j   = S(Q_j d_s0 -> d_s) * Q_j * A_j,   S(a -> b) = minimal rotation.
// W_j d_c = d_s exactly. The twist about the bone is the source's own: writing
// Q_j = swing * twist(d_s0, theta), W_j = S' * A_j * twist(d_c, theta) with S' a pure swing,
// i.e. the minimal-twist (swing-twist) decomposition with the twist angle copied. When source
// and target rest directions agree, A_j = I and W_j = Q_j. Local rotations follow as
// L_j = W_parent^T W_j. Mapped joints with nothing to aim at (head, CMU toes' end) take
// W_j = Q_j A_p, A_p the nearest aimed ancestor's alignment, so they keep their rest relation to
// the parent bone. Unmapped canonical joints take the identity local rotation (see
// bvh_joint_mapping.h).
//
// Root position: scale * (world position of the source pelvis joint), metres, optionally raised
// by the rest pelvis-height difference (paper sec. 6, "Root position").
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/motion/bvh.h"
#include "core/motion/bvh_joint_mapping.h"
#include "core/motion/bvh_pose.h"
#include "core/skeleton/skeleton.h"

namespace aura {

struct RetargetOptions {
  // Metres per file unit (--source-scale); used when > 0.
  double source_scale = 0.0;
  // Otherwise: the actor's stature in metres; scale = height / SourceRestStature().
  double source_height_m = 0.0;
  // Add (target rest pelvis height - scaled source rest pelvis height above its soles) to the
  // root's y so that a taller or shorter target neither floats nor sinks.
  bool match_root_height = false;
};

// Metres per file unit from the options; INVALID_ARGUMENT if neither is positive.
absl::StatusOr<double> SourceScale(const BvhClip& clip, const BvhJointMapping& source,
                                   const RetargetOptions& options);

// The model: built once per (clip skeleton, map, target), then used for every frame.
class BoneDirectionRetargeter {
 public:
  static absl::StatusOr<BoneDirectionRetargeter> Create(const BvhClip& clip,
                                                        const BvhJointMapping& source,
                                                        const Skeleton& target,
                                                        const RetargetOptions& options);

  // Canonical pose from one source frame's local transforms (EvaluateBvhFrame). `world` is
  // scratch, sized on first use; no allocation afterwards.
  void Retarget(const BvhLocalPose& local, BvhWorldPose* world, Pose* out) const;

  double scale() const { return scale_; }  // metres per file unit
  // Canonical joint whose rest position j aims at; -1: none; kEndSite: j's End Site.
  static constexpr int kEndSite = -2;
  int aim(int joint) const { return aim_[joint]; }
  // A_j above; joints that aim at nothing inherit their nearest ancestor's.
  const Eigen::Quaterniond& rest_alignment(int joint) const { return alignment_[joint]; }

 private:
  BoneDirectionRetargeter() = default;
  BvhClip rig_;  // the source hierarchy only (no frames)
  std::array<int, kNumJoints> source_{};
  std::array<int, kNumJoints> aim_{};
  std::array<Eigen::Vector3d, kNumJoints> canonical_direction_{};
  std::array<Eigen::Quaterniond, kNumJoints> alignment_{};
  double scale_ = 1.0;
  double root_lift_m_ = 0.0;
};

struct RetargetedMotion {
  std::vector<Pose> poses;  // one per frame, canonical skeleton, metres
  double scale = 1.0;       // metres per file unit used
  double frame_time_s = 0.0;
};

// Every frame of `clip`.
absl::StatusOr<RetargetedMotion> RetargetClip(const BvhClip& clip, const BvhJointMapping& source,
                                              const Skeleton& target,
                                              const RetargetOptions& options);

}  // namespace aura
