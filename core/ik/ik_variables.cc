#include "core/ik/ik_variables.h"

#include "core/ik/so3.h"

namespace aura::ik {

VariableLayout MakeVariableLayout(const std::array<std::array<bool, kNumJoints>, 2>& joints,
                                  const std::array<bool, 2>& root_translation) {
  VariableLayout layout;
  int next = 0;
  for (int c = 0; c < 2; ++c) {
    CharacterColumns& cols = layout.character[c];
    cols.translation = root_translation[c] ? next : -1;
    if (root_translation[c]) next += 3;
    for (int j = 0; j < kNumJoints; ++j) {
      cols.rotation[j] = joints[c][j] ? next : -1;
      if (joints[c][j]) next += 3;
    }
  }
  layout.num_parameters = next;
  return layout;
}

void ApplyIncrement(const VariableLayout& layout, const Eigen::VectorXd& delta,
                    std::array<Pose, 2>* poses) {
  for (int c = 0; c < 2; ++c) {
    const CharacterColumns& cols = layout.character[c];
    Pose& pose = (*poses)[c];
    if (cols.translation >= 0) pose.root_position += delta.segment<3>(cols.translation);
    for (int j = 0; j < kNumJoints; ++j) {
      if (cols.rotation[j] < 0) continue;
      Eigen::Quaterniond& q = pose.local_rotations[j];
      q = q * ExpQuaternion(delta.segment<3>(cols.rotation[j]));
      q.normalize();
    }
  }
}

}  // namespace aura::ik
