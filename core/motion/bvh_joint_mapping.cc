#include "core/motion/bvh_joint_mapping.h"

#include <algorithm>
#include <optional>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "core/motion/bvh_pose.h"
#include "core/skeleton/skeleton.h"

namespace aura {
namespace {

// Debian's Abseil has its own string_view; std::string_view does not convert implicitly.
inline absl::string_view Av(std::string_view s) { return {s.data(), s.size()}; }

}  // namespace

absl::StatusOr<BvhJointMapping> MapBvhJoints(const BvhClip& clip, const JointMap& map) {
  BvhJointMapping out;
  out.map_name = map.name;
  out.source_joint.fill(-1);
  std::vector<std::string> names;
  for (const BvhJoint& joint : clip.joints) names.push_back(joint.name);
  const JointNameMatcher matcher(names);
  std::vector<int> used_by(clip.joints.size(), -1);
  for (const auto& [name, joint] : map.entries) {
    if (out.source_joint[joint] >= 0) continue;  // an earlier alternative won
    const int s = matcher.Find(name);
    if (s < 0) continue;
    if (used_by[s] >= 0) {
      return absl::InvalidArgumentError(absl::StrCat("map '", map.name, "': source joint '", name,
                                                     "' named for two canonical joints"));
    }
    used_by[s] = joint;
    out.source_joint[joint] = s;
    ++out.num_mapped;
  }
  std::vector<std::string> missing;
  for (int j : kRequiredSourceJoints) {
    if (out.source_joint[j] < 0) missing.emplace_back(kJointNames[j]);
  }
  if (!missing.empty()) {
    return absl::InvalidArgumentError(absl::StrCat("map '", map.name, "' leaves required joints ",
                                                   "unmapped: ", absl::StrJoin(missing, ", ")));
  }
  for (int j = 1; j < kNumJoints; ++j) {
    if (out.source_joint[j] < 0) continue;
    int a = kJointParents[j];
    while (a >= 0 && out.source_joint[a] < 0) a = kJointParents[a];
    int s = clip.joints[out.source_joint[j]].parent;
    while (s >= 0 && s != out.source_joint[a]) s = clip.joints[s].parent;
    if (s < 0) {
      return absl::InvalidArgumentError(
          absl::StrCat("map '", map.name, "': '", clip.joints[out.source_joint[j]].name, "' (",
                       Av(kJointNames[j]), ") is not below '",
                       clip.joints[out.source_joint[a]].name, "' (", Av(kJointNames[a]), ")"));
    }
  }
  for (size_t k = 0; k < clip.joints.size(); ++k) {
    if (used_by[k] < 0) out.unused_source_joints.push_back(clip.joints[k].name);
  }
  return out;
}

absl::StatusOr<BvhJointMapping> AutoMapBvhJoints(const BvhClip& clip) {
  std::optional<BvhJointMapping> best;
  std::vector<std::string> failures;
  for (const JointMap* map : BuiltInJointMaps(JointMapUse::kMotionClip)) {
    absl::StatusOr<BvhJointMapping> s = MapBvhJoints(clip, *map);
    if (!s.ok()) {
      failures.push_back(std::string(s.status().message()));
    } else if (!best || s->num_mapped > best->num_mapped) {
      best = *std::move(s);
    }
  }
  if (!best) {
    return absl::InvalidArgumentError(absl::StrCat("no built-in joint map fits this BVH (",
                                                   absl::StrJoin(failures, "; "),
                                                   "); supply a map file"));
  }
  return *std::move(best);
}

double SourceRestStature(const BvhClip& clip, const BvhJointMapping& source) {
  BvhLocalPose local;
  BvhWorldPose world;
  BvhRestPose(clip, &local);
  BvhForwardKinematics(clip, local, &world);
  const double floor = BvhLowestHeight(clip, world);
  const int head = source.source_joint[kHead];
  const BvhJoint& h = clip.joints[head];
  if (h.has_end_site && h.end_site.y() > 0.5 * h.end_site.norm()) {
    return BvhEndSitePosition(clip, world, head).y() - floor;
  }
  return (world.position[head].y() - floor) / kHeadJointStatureFraction;
}

}  // namespace aura
