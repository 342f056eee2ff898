// A two-person BVH pair turned into the canonical source poses a Retarget stream carries:
// the same reading, joint mapping, scale rule and bone-direction mapping as the batch tool
// (core/retarget/batch_retarget.cc), so that streaming and batch see identical input frames.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/motion/bvh.h"
#include "core/motion/bvh_joint_mapping.h"
#include "core/skeleton/skeleton.h"

namespace aura::client {

struct SourcePair {
  std::array<BvhClip, 2> clip;         // actor A, actor B; one shared world frame
  std::array<BvhJointMapping, 2> map;  // BVH joint -> canonical joint
  double scale_m_per_unit = 1;         // one scale for both actors (they share a frame)
  std::string scale_rule;              // how the scale was chosen, for the log
  double frame_time_s = 0;             // actor A's; both clips are assumed to share it
};

// source_scale > 0: metres per file unit; else source_height_m > 0: the actors' stature;
// else 1 for Aura's canonical clips and a 1.70 m stature otherwise (batch's rule).
absl::StatusOr<SourcePair> LoadSourcePair(const std::array<std::string, 2>& bvh_paths,
                                          double source_scale, double source_height_m);

// Both actors' motion on the given source skeletons (a registered character's or the actor's
// fitted one), one pose per frame, truncated to the shorter clip.
absl::StatusOr<std::array<std::vector<Pose>, 2>> SourcePoses(
    const SourcePair& pair, const std::array<Skeleton, 2>& source_skeletons);

// The actor's own skeleton from the BVH rest offsets (skeleton_from_bvh.h), with the
// unmapped joints placed from `template_skeleton` (the server's family template).
absl::StatusOr<std::array<Skeleton, 2>> FitActorSkeletons(const SourcePair& pair,
                                                          const Skeleton& template_skeleton);

}  // namespace aura::client
