#include "core/skeleton/joints.h"

#include <string>

namespace aura {

int MirrorJoint(int joint) {
  static const std::array<int, kNumJoints> mirror = [] {
    std::array<int, kNumJoints> m{};
    for (int j = 0; j < kNumJoints; ++j) {
      std::string_view name = kJointNames[j];
      m[j] = j;
      auto swap_prefix = [&](std::string_view from, std::string_view to) {
        if (name.substr(0, from.size()) != from) return false;
        std::string other(to);
        other += name.substr(from.size());
        m[j] = *JointByName(other);
        return true;
      };
      if (!swap_prefix("left_", "right_")) swap_prefix("right_", "left_");
    }
    return m;
  }();
  return mirror[joint];
}

std::optional<int> JointByName(std::string_view name) {
  for (int j = 0; j < kNumJoints; ++j) {
    if (kJointNames[j] == name) return j;
  }
  return std::nullopt;
}

}  // namespace aura
