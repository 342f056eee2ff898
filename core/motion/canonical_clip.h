// Canonical poses as a BVH clip and back: the clip Aura writes for a retargeted character
// (the canonical 52-joint skeleton with that character's bone lengths, metres, ZYX Euler
// channels), readable by any BVH tool and by Aura itself.
#pragma once

#include <vector>

#include "absl/status/statusor.h"
#include "core/motion/bvh.h"
#include "core/skeleton/skeleton.h"

namespace aura {

// skeleton: rest joint positions (metres). poses: one per frame. The clip's joints are the
// canonical joints in depth-first order (BVH needs it) with SMPL-H names; offsets are the rest
// offsets in metres (file unit = 1 m); the root has 6 channels, the others 3; every rotation
// is Zrotation Yrotation Xrotation (R = Rz Ry Rx), unwrapped so curves stay continuous.
// Leaf joints get an End Site continuing their bone.
BvhClip MakeCanonicalClip(const Skeleton& skeleton, const std::vector<Pose>& poses,
                          double frame_time_s);

// The inverse for clips whose joints are exactly the canonical ones (by name, any order):
// the poses and skeleton they hold, in metres times `metres_per_unit`.
struct CanonicalMotion {
  Skeleton skeleton;
  std::vector<Pose> poses;
  double frame_time_s = 0;
};
absl::StatusOr<CanonicalMotion> ReadCanonicalClip(const BvhClip& clip, double metres_per_unit = 1);

}  // namespace aura
