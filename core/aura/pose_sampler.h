// Random plausible poses of the canonical skeleton, for sizing the bounding cylinders of the
// body parts (body_parts.h) so that they hold the deforming skin and aura in any pose the
// retargeter may produce.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/skeleton/skeleton.h"

namespace aura {

// Range of motion of one joint, in its parent's frame, relative to the rest pose.
struct JointLimit {
  enum class Kind { kFixed, kCone, kHinge };
  Kind kind = Kind::kFixed;
  // kCone: swing of the bone direction up to max_swing_deg about any perpendicular axis,
  // then a twist about the bone of up to +-max_twist_deg.
  double max_swing_deg = 0, max_twist_deg = 0;
  // kHinge: rotation in [min_deg, max_deg] about cross(bone direction, flex_toward), i.e.
  // the bone swings toward `flex_toward` (rest frame) for positive angles.
  Eigen::Vector3d flex_toward = Eigen::Vector3d::Zero();
  double min_deg = 0, max_deg = 0;
};

// The limits used by the sampler: elbows and knees are hinges (forearm toward +Z, shin toward
// -Z), shoulders and hips cones, spine/neck small cones, finger segments hinges curling
// toward the palm (-Y in the rest pose), the root fixed. Left and right mirror each other.
JointLimit PlausibleLimit(int joint);

// Rest direction (unit, rest frame == joint frame at rest) of the bone that `joint` rotates:
// toward its main child (wrist: middle finger, spine3: neck, pelvis: spine1); for a leaf joint
// the direction of its own bone.
Eigen::Vector3d BoneDirection(const Skeleton& skeleton, int joint);

// `count` poses with every joint rotation drawn uniformly within PlausibleLimit, root at its
// rest position with identity rotation. Deterministic for a given seed.
std::vector<Pose> SamplePlausiblePoses(const Skeleton& skeleton, int count, uint32_t seed);

}  // namespace aura
