// Applying a joint map (core/skeleton/joint_map.h) to a skinned-mesh rig: which source joint
// gives each of the 52 canonical joints its rest position, and which canonical joint each
// source joint's skin weight goes to.
//
// Several source joints may name the same canonical joint: the FIRST listed one present gives
// the canonical joint its rest position (its bone head), the others only hand it their skin
// weight (MakeHuman's five toe bases all feed left_foot). A canonical joint with no source
// joint present makes the rig unmappable. Source joints not in the map are folded into their
// nearest mapped ancestor (weight_folding.h). Names match as joint_map.h says.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/skeleton/joint_map.h"
#include "core/skeleton/joints.h"

namespace aura {

// A map applied to one rig.
struct JointMapping {
  std::string table_name;
  // Source joint giving each canonical joint its position.
  std::array<int, kNumJoints> position_source{};
  // Canonical joint of each source joint, -1 where the map does not list it.
  std::vector<int> canonical_of_source;
  // Canonical joints found, out of kNumJoints; for auto-detection.
  int coverage = 0;
  // Canonical names without a source joint (empty when complete).
  std::vector<std::string> missing;
  bool complete() const { return coverage == kNumJoints; }
};

// Applies `map` to the source joint names; never fails (see complete()/missing).
JointMapping ApplyJointMap(const JointMap& map, const std::vector<std::string>& names);

// Picks the built-in skinned-mesh map with the highest coverage of `names`. Fails with an
// ImportError kUnmappedRig (import_status.h), listing the best map's missing canonical joints,
// unless that map is complete.
absl::StatusOr<JointMapping> DetectJointMap(const std::vector<std::string>& names);

// Same check for a user map: fails with kUnmappedRig listing missing joints.
absl::StatusOr<JointMapping> ResolveJointMap(const JointMap& map,
                                             const std::vector<std::string>& names);

}  // namespace aura
