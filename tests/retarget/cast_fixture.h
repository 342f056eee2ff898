// The built-in cast as loaded from the suite's build_test_cast fixture (AURA_TEST_CAST_DIR),
// once per test binary.
#pragma once

#include <gtest/gtest.h>

#include "core/character/asset_directory.h"
#include "core/retarget/runtime_character.h"

namespace aura::testing_retarget {

inline const AssetDirectory& Cast() {
  static const AssetDirectory* cast = [] {
    absl::StatusOr<AssetDirectory> dir = LoadAssetDirectory(AURA_TEST_CAST_DIR);
    if (!dir.ok()) {
      ADD_FAILURE() << dir.status();
      return new AssetDirectory;
    }
    return new AssetDirectory(*std::move(dir));
  }();
  return *cast;
}

inline RuntimeCharacter Character(const std::string& name) {
  absl::StatusOr<CharacterModelPtr> m = Cast().Find(name);
  if (!m.ok()) {
    ADD_FAILURE() << m.status();
    return {};
  }
  return MakeRuntimeCharacter(*m);
}

// Two people facing each other `distance_m` apart (A at the origin facing +Z, B facing -Z),
// swaying slightly with the frame number; A's right arm reaches forward to B's shoulder height.
inline std::array<Pose, 2> FacingPair(const Skeleton& a, const Skeleton& b, double distance_m,
                                      int frame) {
  std::array<Pose, 2> p = {Pose::Rest(a), Pose::Rest(b)};
  const double sway = 0.03 * std::sin(0.4 * frame);
  p[0].root_position += Eigen::Vector3d(sway, 0, 0);
  p[1].root_position += Eigen::Vector3d(-sway, 0, distance_m);
  p[1].local_rotations[kPelvis] = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitY());
  // From the A-pose (arm ~40 degrees below horizontal, out to -X), swing the right arm forward.
  p[0].local_rotations[kRightShoulder] =
      Eigen::AngleAxisd(-1.0, Eigen::Vector3d::UnitY()) *
      Eigen::AngleAxisd(0.5 + 0.05 * std::sin(0.3 * frame), Eigen::Vector3d::UnitZ());
  return p;
}

}  // namespace aura::testing_retarget
