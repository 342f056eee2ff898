#include "core/ik/pose_blend.h"

namespace aura::ik {

void BlendPoses(const Pose& previous, const Pose& solved, double factor, Pose* out) {
  out->root_position = (1 - factor) * previous.root_position + factor * solved.root_position;
  for (int j = 0; j < kNumJoints; ++j) {
    // Eigen's slerp already picks the shorter arc (it flips on a negative dot product).
    out->local_rotations[j] =
        previous.local_rotations[j].slerp(factor, solved.local_rotations[j]).normalized();
  }
}

}  // namespace aura::ik
