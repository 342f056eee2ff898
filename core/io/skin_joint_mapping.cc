#include "core/io/skin_joint_mapping.h"

#include "core/io/import_status.h"

namespace aura {
namespace {

std::string MissingMessage(const JointMapping& m) {
  std::string msg = "rig cannot be mapped with table '" + m.table_name +
                    "': " + std::to_string(kNumJoints - m.coverage) +
                    " canonical joints have no source "
                    "joint (";
  for (size_t i = 0; i < m.missing.size(); ++i) msg += (i ? ", " : "") + m.missing[i];
  return msg + "); supply a joint map file (\"source_name canonical_name\" per line)";
}

}  // namespace

JointMapping ApplyJointMap(const JointMap& map, const std::vector<std::string>& names) {
  JointMapping m;
  m.table_name = map.name;
  m.position_source.fill(-1);
  m.canonical_of_source.assign(names.size(), -1);
  const JointNameMatcher matcher(names);
  for (const auto& [source, joint] : map.entries) {
    const int index = matcher.Find(source);
    if (index < 0 || m.canonical_of_source[index] != -1) continue;
    m.canonical_of_source[index] = joint;
    if (m.position_source[joint] == -1) m.position_source[joint] = index;
  }
  for (int j = 0; j < kNumJoints; ++j) {
    if (m.position_source[j] >= 0) {
      ++m.coverage;
    } else {
      m.missing.emplace_back(kJointNames[j]);
    }
  }
  return m;
}

absl::StatusOr<JointMapping> ResolveJointMap(const JointMap& map,
                                             const std::vector<std::string>& names) {
  JointMapping m = ApplyJointMap(map, names);
  if (!m.complete()) return ImportError(ImportFailure::kUnmappedRig, "", MissingMessage(m));
  return m;
}

absl::StatusOr<JointMapping> DetectJointMap(const std::vector<std::string>& names) {
  JointMapping best;
  for (const JointMap* map : BuiltInJointMaps(JointMapUse::kSkinnedMesh)) {
    JointMapping m = ApplyJointMap(*map, names);
    if (m.coverage > best.coverage || best.table_name.empty()) best = std::move(m);
  }
  if (!best.complete()) {
    return ImportError(ImportFailure::kUnmappedRig, "",
                       "no built-in joint table fits (best: " + best.table_name + ", " +
                           std::to_string(best.coverage) + "/52). " + MissingMessage(best));
  }
  return best;
}

}  // namespace aura
