// Anthropometric proportions of the built-in bodies: the 52 SMPL-H joint positions of a body
// shape, and the few hand/foot landmarks the body surface needs beyond the joints.
//
// Rest pose (the "A-pose" of every built-in body): standing straight, metres, +Y up, facing
// +Z, left side at +X, soles on y = 0. Arms hang in the frontal plane 40 degrees below the
// horizontal, elbows and wrists straight; palms face down and 25 degrees backward with the
// thumb forward; fingers straight, spread about 8 degrees apart, the thumb opened 45 degrees
// away from the index finger toward the palm side. Legs straight, each abducted about 2.5
// degrees so the feet stand slightly wider than the hips; feet point along +Z.
//
// Joint heights follow Drillis & Contini's segment fractions of stature H (knee 0.285 H, hip
// 0.515 H, shoulder 0.80 H, head joint 0.895 H, crown 1.0 H), breadths are scaled by
// shoulder_width / hip_width, limbs by arm_length / leg_length (the trunk between hip and
// neck absorbs the leg-length change so the stature is kept), and the female blend narrows
// the shoulders and widens the hips by 8%.
#pragma once

#include <Eigen/Core>

#include "core/body/body_shape.h"
#include "core/skeleton/skeleton.h"

namespace aura {

// Joint positions of `shape` (ValidateBodyShape must pass) in the rest pose above.
Skeleton SkeletonForShape(const BodyShape& shape);

// Orthonormal frame of a hand at rest, derived from its joints (any skeleton, any pose of the
// arm): u along the middle finger's metacarpal (wrist -> middle1), s across the knuckles
// toward the thumb side (pinky1 -> index1), n = the palm normal (pointing out of the palm).
struct HandFrame {
  Eigen::Vector3d u, s, n;
  double length;  // hand length estimate, wrist to middle fingertip, metres
};
HandFrame HandFrameOf(const Skeleton& skeleton, bool left);

// Fingertip (end of the distal segment, centre of the tip's rounding) of the finger whose
// third joint is `joint3` (e.g. kLeftIndex3): the distal segment continues the middle one.
Eigen::Vector3d FingertipCentre(const Skeleton& skeleton, int joint3);

}  // namespace aura
