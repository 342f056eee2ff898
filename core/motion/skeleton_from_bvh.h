// The source actor's own canonical skeleton from a BVH clip: rest joint positions in metres
// estimated from the BVH rest offsets (skeleton_from_positions.h does the same for capture
// rigs that record joint positions only), so that a body with the actor's bone lengths can be
// built elsewhere and the retargeted motion replayed on it reproduces the capture's joint
// positions.
//
// Mapped canonical joints sit at their source joints' rest positions times the scale. Unmapped
// ones are placed from a template skeleton (any canonical Skeleton, e.g. a default body):
//   - inside a chain (spine2 between spine1 and spine3): on the straight line between the
//     mapped ancestor and the mapped joint it aims at, at the template's length fraction;
//   - beyond the last mapped joint (fingers, third finger segments, toes): the template's
//     offsets, turned by the mapped ancestor's rest alignment (bone_direction_retarget.h: the
//     rotation from the template's rest bone direction to the source's, so fingers of a T-pose
//     source point along its T-pose arm) and scaled by source / template head-joint height.
// The result is shifted so that the lowest rest point (joints and End Sites) lies on y = 0 and
// the pelvis on x = z = 0; axes as the source's (assumed canonical, bvh_joint_mapping.h). The
// source's rest pose is kept (a T-pose source gives a T-pose skeleton): Skeleton rest frames
// are world-aligned whatever the pose.
#pragma once

#include "absl/status/statusor.h"
#include "core/motion/bvh.h"
#include "core/motion/bvh_joint_mapping.h"
#include "core/skeleton/skeleton.h"

namespace aura {

// scale: metres per file unit (SourceScale()). template_skeleton: metres, canonical rest.
absl::StatusOr<Skeleton> EstimateSkeletonFromBvh(const BvhClip& clip, const BvhJointMapping& source,
                                                 double scale, const Skeleton& template_skeleton);

}  // namespace aura
