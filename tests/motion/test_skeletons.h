// Known-answer fixtures for the motion tests: hand-made canonical skeletons (T- and A-pose),
// random poses, and a BVH clip that plays canonical poses on a canonical-named hierarchy.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "core/motion/bvh.h"
#include "core/skeleton/skeleton.h"

namespace aura::testing {

// An adult of about `height` metres, feet on y = 0, facing +Z. a_pose: arms 40 degrees below
// the horizontal (else a T-pose); `limb_scale` stretches arms and legs (proportions differ).
Skeleton TestSkeleton(bool a_pose, double height = 1.75, double limb_scale = 1.0);

// A pose with every local rotation random within `max_angle_rad` of the identity.
Pose RandomPose(const Skeleton& skeleton, std::mt19937& rng, double max_angle_rad);

// A BVH clip with the 52 canonical joints (canonical names, depth-first order), the rest pose
// of `rest` in file units (units_per_metre), root channels "Xposition Yposition Zposition
// Zrotation Xrotation Yrotation", others "Zrotation Xrotation Yrotation", End Sites on leaves,
// and one frame per pose.
BvhClip CanonicalBvh(const Skeleton& rest, const std::vector<Pose>& poses, double units_per_metre);

// "pelvis pelvis\nleft_hip left_hip\n..." for CanonicalBvh clips.
std::string IdentityMapText();

}  // namespace aura::testing
