// The source actor's own canonical skeleton from a position-only capture rig: the bone lengths
// it measures (skeleton_from_bvh.h does the same from a BVH clip's rest offsets).
//
// For every observed canonical joint j (PositionLayout) with a nearest observed canonical
// ancestor a, the distance |x_j - x_a| is measured on each of the first N frames where both are
// present (NaN rows are absent) and its median taken: a robust length, unlike the mean, under
// the trackers' occasional wild joints. The template's rest offsets on the canonical path
// a -> j are scaled by median / |rest_j - rest_a|; unobserved joints beyond (fingers, head
// children) take their parent offset's scale. Offset directions, i.e. the rest pose, stay the
// template's, so any template in the canonical axes works.
#pragma once

#include <Eigen/Core>
#include <span>

#include "absl/status/statusor.h"
#include "core/motion/capture_layouts.h"
#include "core/skeleton/skeleton.h"

namespace aura {

// One capture frame: layout.joint_names.size() x 3 positions in metres (any world frame);
// a row of NaN marks a joint the rig did not see.
using JointPositionFrame = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

// Uses frames[0, min(num_frames, frames.size())). INVALID_ARGUMENT on a frame of the wrong
// size or when no segment was ever seen.
absl::StatusOr<Skeleton> EstimateSkeletonFromPositions(const PositionLayout& layout,
                                                       const Skeleton& template_skeleton,
                                                       std::span<const JointPositionFrame> frames,
                                                       int num_frames);

}  // namespace aura
