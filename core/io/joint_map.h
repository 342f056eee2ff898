// Mapping a source rig's joint names onto the canonical 52-joint skeleton (joints.h).
//
// A JointMapTable lists (source name, canonical joint) pairs. Several source joints may name
// the same canonical joint: the FIRST listed one gives the canonical joint its rest position
// (its bone head), the others only hand it their skin weight (MakeHuman's five toe bases all
// feed left_foot). A canonical joint with no source joint present makes the rig unmappable.
// Source joints not in the table are folded into their nearest mapped ancestor
// (weight_folding.h).
//
// Name matching: exact, else after dropping a namespace prefix up to the last ':' of the
// source name ("mixamorig:LeftArm", "mixamorig1:LeftArm" -> "LeftArm"). Exact matches win.
//
// Map file format (one pair per line, for rigs without a built-in table):
//   # comment to end of line; blank lines ignored
//   <source_name> <canonical_name>      e.g. "Bip01_L_UpperArm left_shoulder"
// Names are whitespace-separated and may not contain spaces; canonical names are those of
// kJointNames. Order matters only for the position rule above.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/io/import_error.h"
#include "core/skeleton/joints.h"

namespace aura {

struct JointMapTable {
  std::string name;  // "makehuman", "mixamo", or the map file's path
  std::vector<std::pair<std::string, int>> entries;  // source name -> canonical joint index
};

// Built-in tables; each entry's choice is documented in joint_map.cc.
const JointMapTable& MakeHumanJointMap();  // MakeHuman 1.x default rig (163 bones)
const JointMapTable& MixamoJointMap();     // Mixamo, names with or without "mixamorig:"

// Parses the map file format above. `label` names the source in error messages.
Result<JointMapTable> ParseJointMap(std::string_view text, const std::string& label);
Result<JointMapTable> LoadJointMapFile(const std::string& path);

// A table applied to one rig.
struct JointMapping {
  std::string table_name;
  // Source joint giving each canonical joint its position.
  std::array<int, kNumJoints> position_source{};
  // Canonical joint of each source joint, -1 where the table does not list it.
  std::vector<int> canonical_of_source;
  // Canonical joints found, out of kNumJoints; for auto-detection.
  int coverage = 0;
  // Canonical names without a source joint (empty when complete).
  std::vector<std::string> missing;
  bool complete() const { return coverage == kNumJoints; }
};

// Applies `table` to the source joint names; never fails (see complete()/missing).
JointMapping ApplyJointMap(const JointMapTable& table, const std::vector<std::string>& names);

// Picks the built-in table with the highest coverage of `names`. Fails with kUnmappedRig,
// listing the best table's missing canonical joints, unless that table is complete.
Result<JointMapping> DetectJointMap(const std::vector<std::string>& names);

// Same check for a user table: fails with kUnmappedRig listing missing joints.
Result<JointMapping> ResolveJointMap(const JointMapTable& table,
                                     const std::vector<std::string>& names);

}  // namespace aura
