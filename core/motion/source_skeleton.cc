#include "core/motion/source_skeleton.h"

#include <algorithm>
#include <fstream>
#include <optional>
#include <sstream>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "core/motion/bvh_pose.h"
#include "core/skeleton/skeleton.h"

namespace aura {
namespace {

// Debian's Abseil has its own string_view; std::string_view does not convert implicitly.
inline absl::string_view Av(std::string_view s) { return {s.data(), s.size()}; }

using Entries = std::vector<std::pair<std::string, int>>;

// Adds the left entries and their mirror images; `l`/`r` are the side prefixes of each rig.
SourceJointMap Sided(std::string name, Entries mid, const Entries& left, std::string_view l,
                     std::string_view r) {
  SourceJointMap map{std::move(name), std::move(mid)};
  for (const auto& [source, joint] : left) {
    map.entries.push_back({source, joint});
    map.entries.push_back(
        {absl::StrCat(Av(r), Av(std::string_view(source).substr(l.size()))), MirrorJoint(joint)});
  }
  return map;
}

}  // namespace

// CMU (cgspeed conversion, Debian's assimp-testmodels): LHipJoint and LowerBack start at the
// hips centre and Neck at Spine1, zero-length links, so they are not canonical joints. The
// collar bones (LeftShoulder) leave from Spine1, which is therefore spine3; spine2 is filled.
// The one CMU finger stands for the hand's mid-line: middle1.
const SourceJointMap& CmuBvhJointMap() {
  static const SourceJointMap map = Sided("cmu",
                                          {{"Hips", kPelvis},
                                           {"hip", kPelvis},
                                           {"Spine", kSpine1},
                                           {"Spine1", kSpine3},
                                           {"Neck1", kNeck},
                                           {"Head", kHead},
                                           {"LFingers", kLeftMiddle1},
                                           {"RFingers", kRightMiddle1},
                                           {"LThumb", kLeftThumb1},
                                           {"RThumb", kRightThumb1}},
                                          {{"LeftUpLeg", kLeftHip},
                                           {"LeftLeg", kLeftKnee},
                                           {"LeftFoot", kLeftAnkle},
                                           {"LeftToeBase", kLeftFoot},
                                           {"LeftShoulder", kLeftCollar},
                                           {"LeftArm", kLeftShoulder},
                                           {"LeftForeArm", kLeftElbow},
                                           {"LeftHand", kLeftWrist},
                                           {"LeftHandIndex1", kLeftMiddle1}},
                                          "Left", "Right");
  return map;
}

// Poser/Daz (the salsa pair): lThigh shares the hip socket with lButtock and carries the femur's
// rotation, so it is left_hip. The collars leave from chest, so chest is spine3 and spine2 is
// filled. Two finger segments: the third is filled.
const SourceJointMap& PoserBvhJointMap() {
  static const SourceJointMap map =
      Sided("poser",
            {{"hip", kPelvis},
             {"abdomen", kSpine1},
             {"chest", kSpine3},
             {"neck", kNeck},
             {"head", kHead}},
            {{"lThigh", kLeftHip},     {"lShin", kLeftKnee},     {"lFoot", kLeftAnkle},
             {"lToe", kLeftFoot},      {"lCollar", kLeftCollar}, {"lShldr", kLeftShoulder},
             {"lForeArm", kLeftElbow}, {"lHand", kLeftWrist},    {"lThumb1", kLeftThumb1},
             {"lThumb2", kLeftThumb2}, {"lThumb3", kLeftThumb3}, {"lIndex1", kLeftIndex1},
             {"lIndex2", kLeftIndex2}, {"lIndex3", kLeftIndex3}, {"lMid1", kLeftMiddle1},
             {"lMid2", kLeftMiddle2},  {"lMid3", kLeftMiddle3},  {"lRing1", kLeftRing1},
             {"lRing2", kLeftRing2},   {"lRing3", kLeftRing3},   {"lPinky1", kLeftPinky1},
             {"lPinky2", kLeftPinky2}, {"lPinky3", kLeftPinky3}},
            "l", "r");
  return map;
}

// MotionBuilder-style names (Boxing_Toes.bvh): LeftShoulder is the upper arm here, LeftCollar
// the clavicle; collars leave from Chest, so Chest is spine3.
const SourceJointMap& MocapBvhJointMap() {
  static const SourceJointMap map = Sided(
      "mocap",
      {{"Hips", kPelvis}, {"Ab", kSpine1}, {"Chest", kSpine3}, {"Neck", kNeck}, {"Head", kHead}},
      {{"LeftHip", kLeftHip},
       {"LeftKnee", kLeftKnee},
       {"LeftAnkle", kLeftAnkle},
       {"LeftToes", kLeftFoot},
       {"LeftCollar", kLeftCollar},
       {"LeftShoulder", kLeftShoulder},
       {"LeftElbow", kLeftElbow},
       {"LeftWrist", kLeftWrist}},
      "Left", "Right");
  return map;
}

// Aura's own output (canonical_clip.h): the SMPL-H names themselves.
const SourceJointMap& CanonicalBvhJointMap() {
  static const SourceJointMap map = [] {
    SourceJointMap m{"canonical", {}};
    for (int j = 0; j < kNumJoints; ++j) m.entries.push_back({std::string(kJointNames[j]), j});
    return m;
  }();
  return map;
}

std::vector<const SourceJointMap*> BuiltInBvhJointMaps() {
  return {&CmuBvhJointMap(), &PoserBvhJointMap(), &MocapBvhJointMap(), &CanonicalBvhJointMap()};
}

absl::StatusOr<SourceJointMap> ParseSourceJointMap(std::string_view text, std::string_view label) {
  SourceJointMap map{std::string(label), {}};
  int line_number = 0;
  for (absl::string_view line : absl::StrSplit(Av(text), '\n')) {
    ++line_number;
    line = line.substr(0, line.find('#'));
    std::vector<absl::string_view> words =
        absl::StrSplit(line, absl::ByAnyChar(" \t\r"), absl::SkipEmpty());
    if (words.empty()) continue;
    const std::optional<int> joint =
        words.size() == 2 ? JointByName(std::string_view(words[1].data(), words[1].size()))
                          : std::nullopt;
    if (!joint) {
      return absl::InvalidArgumentError(
          absl::StrCat(Av(label), ":", line_number,
                       ": expected '<source_name> <canonical_name>' with a canonical "
                       "name from joints.h, got '",
                       line, "'"));
    }
    map.entries.push_back({std::string(words[0]), *joint});
  }
  if (map.entries.empty())
    return absl::InvalidArgumentError(absl::StrCat(Av(label), ": empty map"));
  return map;
}

absl::StatusOr<SourceJointMap> ReadSourceJointMapFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) return absl::NotFoundError(absl::StrCat(path, ": cannot open"));
  std::stringstream buffer;
  buffer << in.rdbuf();
  return ParseSourceJointMap(buffer.str(), path);
}

absl::StatusOr<SourceSkeleton> MapSourceSkeleton(const BvhClip& clip, const SourceJointMap& map) {
  SourceSkeleton out;
  out.map_name = map.name;
  out.source_joint.fill(-1);
  auto find = [&](std::string_view name) {
    int j = clip.JointIndex(name);
    for (size_t k = 0; j < 0 && k < clip.joints.size(); ++k) {
      const std::string& n = clip.joints[k].name;
      const size_t colon = n.rfind(':');
      if (colon != std::string::npos && n.substr(colon + 1) == name) j = static_cast<int>(k);
    }
    return j;
  };
  std::vector<int> used_by(clip.joints.size(), -1);
  for (const auto& [name, joint] : map.entries) {
    if (out.source_joint[joint] >= 0) continue;  // an earlier alternative won
    const int s = find(name);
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

absl::StatusOr<SourceSkeleton> AutoMapSourceSkeleton(const BvhClip& clip) {
  std::optional<SourceSkeleton> best;
  std::vector<std::string> failures;
  for (const SourceJointMap* map : BuiltInBvhJointMaps()) {
    absl::StatusOr<SourceSkeleton> s = MapSourceSkeleton(clip, *map);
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

double SourceRestStature(const BvhClip& clip, const SourceSkeleton& source) {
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
