#include "core/skeleton/joint_map.h"

#include <array>
#include <fstream>
#include <optional>
#include <sstream>

namespace aura {
namespace {

void Add(JointMap* t, std::string source, Joint joint) {
  t->entries.emplace_back(std::move(source), static_cast<int>(joint));
}

using Entries = std::vector<std::pair<std::string, int>>;

// Adds the left entries and their mirror images; `l`/`r` are the side prefixes of each rig.
JointMap Sided(std::string name, Entries mid, const Entries& left, std::string_view l,
               std::string_view r) {
  JointMap map{std::move(name), std::move(mid)};
  for (const auto& [source, joint] : left) {
    map.entries.push_back({source, joint});
    map.entries.push_back({std::string(r) + source.substr(l.size()), MirrorJoint(joint)});
  }
  return map;
}

// Canonical finger joints of one hand, in (index, middle, ring, pinky, thumb) order; each
// hand's block in joints.h is index, middle, pinky, ring, thumb.
std::array<int, 5> FingerBase(bool left) {
  const int hand = left ? kLeftIndex1 : kRightIndex1;
  return {hand, hand + 3, hand + 9, hand + 6, hand + 12};
}

JointMap BuildMakeHuman() {
  JointMap t{"makehuman", {}};
  // Pelvis: spine05's head is the midpoint between the hips (0.94 m on the average male),
  // where SMPL puts its pelvis; root's head lies 7 cm behind it at the sacrum. root and
  // pelvis.L/.R are unmapped, so they fold into pelvis anyway (nearest mapped ancestor or,
  // for root, the canonical root).
  Add(&t, "spine05", kPelvis);
  // Spine: SMPL's spine1/2/3 sit about 0.11, 0.25 and 0.30 m above the pelvis, spine3 about
  // 0.2 m below the neck, and spine3 parents the neck and collars. spine04 (1.03 m), spine02
  // (1.16 m) and spine01 (1.30 m, parent of neck01 and both clavicles) match that; spine03
  // folds into spine1, breast.L/R into spine3.
  Add(&t, "spine04", kSpine1);
  Add(&t, "spine02", kSpine2);
  Add(&t, "spine01", kSpine3);
  // neck02/neck03 fold into neck; jaw, eyes and all face bones into head.
  Add(&t, "neck01", kNeck);
  Add(&t, "head", kHead);
  for (const bool left : {true, false}) {
    const std::string s = left ? ".L" : ".R";
    const auto j = [left](Joint l, Joint r) { return left ? l : r; };
    // Legs: upperleg02 and lowerleg02 are twist bones inside the thigh and shin; they fold
    // into hip and knee.
    Add(&t, "upperleg01" + s, j(kLeftHip, kRightHip));
    Add(&t, "lowerleg01" + s, j(kLeftKnee, kRightKnee));
    Add(&t, "foot" + s, j(kLeftAnkle, kRightAnkle));
    // SMPL's foot joint is the ball of the foot. The second toe's base gives the position
    // (the foot's long axis runs through the second metatarsal); all five toe bases are
    // listed so that every toe's weight lands in the foot rather than the ankle.
    for (const char* toe : {"toe2-1", "toe1-1", "toe3-1", "toe4-1", "toe5-1"}) {
      Add(&t, toe + s, j(kLeftFoot, kRightFoot));
    }
    // Arms: clavicle's head is the sternoclavicular joint (the collar's pivot); shoulder01
    // (acromion) folds into the collar; upperarm01's head is the glenohumeral joint.
    // upperarm02/lowerarm02 are twist bones and fold into shoulder/elbow; the metacarpals
    // are the palm and fold into the wrist.
    Add(&t, "clavicle" + s, j(kLeftCollar, kRightCollar));
    Add(&t, "upperarm01" + s, j(kLeftShoulder, kRightShoulder));
    Add(&t, "lowerarm01" + s, j(kLeftElbow, kRightElbow));
    Add(&t, "wrist" + s, j(kLeftWrist, kRightWrist));
    // finger1 is the thumb (finger1-1's head at the carpometacarpal joint, as SMPL's thumb1),
    // finger2..5 index..pinky with finger*-1 at the knuckle.
    const std::array<int, 5> base = FingerBase(left);
    const int mh_finger[5] = {2, 3, 4, 5, 1};
    for (int f = 0; f < 5; ++f) {
      for (int seg = 0; seg < 3; ++seg) {
        Add(&t, "finger" + std::to_string(mh_finger[f]) + "-" + std::to_string(seg + 1) + s,
            static_cast<Joint>(base[f] + seg));
      }
    }
  }
  return t;
}

JointMap BuildMixamo() {
  JointMap t{"mixamo", {}};
  // Mixamo's chain is Hips > Spine > Spine1 > Spine2 > Neck > Head, one bone per SMPL joint.
  // End bones (HeadTop_End, *Toe_End, *Hand*4) fold into their parents.
  Add(&t, "Hips", kPelvis);
  Add(&t, "Spine", kSpine1);
  Add(&t, "Spine1", kSpine2);
  Add(&t, "Spine2", kSpine3);
  Add(&t, "Neck", kNeck);
  Add(&t, "Head", kHead);
  for (const bool left : {true, false}) {
    const std::string s = left ? "Left" : "Right";
    const auto j = [left](Joint l, Joint r) { return left ? l : r; };
    Add(&t, s + "UpLeg", j(kLeftHip, kRightHip));
    Add(&t, s + "Leg", j(kLeftKnee, kRightKnee));
    Add(&t, s + "Foot", j(kLeftAnkle, kRightAnkle));
    Add(&t, s + "ToeBase", j(kLeftFoot, kRightFoot));
    Add(&t, s + "Shoulder", j(kLeftCollar, kRightCollar));
    Add(&t, s + "Arm", j(kLeftShoulder, kRightShoulder));
    Add(&t, s + "ForeArm", j(kLeftElbow, kRightElbow));
    Add(&t, s + "Hand", j(kLeftWrist, kRightWrist));
    const std::array<int, 5> base = FingerBase(left);
    const char* finger[5] = {"Index", "Middle", "Ring", "Pinky", "Thumb"};
    for (int f = 0; f < 5; ++f) {
      for (int seg = 0; seg < 3; ++seg) {
        Add(&t, s + "Hand" + finger[f] + std::to_string(seg + 1),
            static_cast<Joint>(base[f] + seg));
      }
    }
  }
  return t;
}

}  // namespace

// Skinned-mesh rigs (glTF).

const JointMap& MakeHumanJointMap() {
  static const JointMap table = BuildMakeHuman();
  return table;
}

const JointMap& MixamoJointMap() {
  static const JointMap table = BuildMixamo();
  return table;
}

// Motion clips (BVH).

// CMU (cgspeed conversion, Debian's assimp-testmodels): LHipJoint and LowerBack start at the
// hips centre and Neck at Spine1, zero-length links, so they are not canonical joints. The
// collar bones (LeftShoulder) leave from Spine1, which is therefore spine3; spine2 is filled.
// The one CMU finger stands for the hand's mid-line: middle1.
const JointMap& CmuJointMap() {
  static const JointMap map = Sided("cmu",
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
const JointMap& PoserJointMap() {
  static const JointMap map =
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
const JointMap& MotionBuilderJointMap() {
  static const JointMap map = Sided(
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
const JointMap& CanonicalJointMap() {
  static const JointMap map = [] {
    JointMap m{"canonical", {}};
    for (int j = 0; j < kNumJoints; ++j) m.entries.push_back({std::string(kJointNames[j]), j});
    return m;
  }();
  return map;
}

std::vector<const JointMap*> BuiltInJointMaps(JointMapUse use) {
  // The one list of built-in conventions: a new rig convention is one more row.
  const struct {
    const JointMap& (*map)();
    JointMapUse use;
  } kBuiltIn[] = {
      {&MakeHumanJointMap, JointMapUse::kSkinnedMesh},
      {&MixamoJointMap, JointMapUse::kSkinnedMesh},
      {&CmuJointMap, JointMapUse::kMotionClip},
      {&PoserJointMap, JointMapUse::kMotionClip},
      {&MotionBuilderJointMap, JointMapUse::kMotionClip},
      {&CanonicalJointMap, JointMapUse::kMotionClip},
  };
  std::vector<const JointMap*> out;
  for (const auto& b : kBuiltIn) {
    if (b.use == use) out.push_back(&b.map());
  }
  return out;
}

absl::StatusOr<JointMap> ParseJointMap(std::string_view text, std::string_view label) {
  JointMap map{std::string(label), {}};
  const std::string prefix = std::string(label) + ": ";
  std::istringstream in{std::string(text)};
  std::string line;
  for (int line_no = 1; std::getline(in, line); ++line_no) {
    if (const size_t hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream fields(line);
    std::string source, canonical, extra;
    if (!(fields >> source)) continue;  // blank or comment-only line
    const auto fail = [&](const std::string& what) {
      return absl::InvalidArgumentError(prefix + "line " + std::to_string(line_no) + ": " + what);
    };
    if (!(fields >> canonical)) return fail("expected \"source_name canonical_name\"");
    if (fields >> extra) return fail("unexpected third field '" + extra + "'");
    const std::optional<int> joint = JointByName(canonical);
    if (!joint) return fail("'" + canonical + "' is not a canonical joint name (see joints.h)");
    map.entries.emplace_back(source, *joint);
  }
  if (map.entries.empty()) return absl::InvalidArgumentError(prefix + "joint map has no entries");
  return map;
}

absl::StatusOr<JointMap> ReadJointMapFile(const std::string& path) {
  std::ifstream file(path);
  if (!file) return absl::NotFoundError(path + ": cannot open joint map file");
  std::ostringstream text;
  text << file.rdbuf();
  return ParseJointMap(text.str(), path);
}

std::string_view StripJointNamespace(std::string_view name) {
  const size_t colon = name.rfind(':');
  return colon == std::string_view::npos ? name : name.substr(colon + 1);
}

JointNameMatcher::JointNameMatcher(const std::vector<std::string>& names) {
  for (int i = static_cast<int>(names.size()) - 1; i >= 0; --i) {  // first occurrence wins
    exact_[names[i]] = i;
    stripped_[StripJointNamespace(names[i])] = i;
  }
}

int JointNameMatcher::Find(std::string_view map_name) const {
  if (auto it = exact_.find(map_name); it != exact_.end()) return it->second;
  if (auto it = stripped_.find(map_name); it != stripped_.end()) return it->second;
  return -1;
}

}  // namespace aura
