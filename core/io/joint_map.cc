#include "core/io/joint_map.h"

#include <fstream>
#include <sstream>
#include <unordered_map>

namespace aura {
namespace {

std::string_view StripNamespace(std::string_view name) {
  const size_t colon = name.rfind(':');
  return colon == std::string_view::npos ? name : name.substr(colon + 1);
}

void Add(JointMapTable* t, std::string source, Joint joint) {
  t->entries.emplace_back(std::move(source), static_cast<int>(joint));
}

// Canonical finger joints of one hand, in (index, middle, ring, pinky, thumb) order; each
// hand's block in joints.h is index, middle, pinky, ring, thumb.
std::array<int, 5> FingerBase(bool left) {
  const int hand = left ? kLeftIndex1 : kRightIndex1;
  return {hand, hand + 3, hand + 9, hand + 6, hand + 12};
}

JointMapTable BuildMakeHuman() {
  JointMapTable t{"makehuman", {}};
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

JointMapTable BuildMixamo() {
  JointMapTable t{"mixamo", {}};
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

std::string MissingMessage(const JointMapping& m) {
  std::string msg = "rig cannot be mapped with table '" + m.table_name +
                    "': " + std::to_string(kNumJoints - m.coverage) +
                    " canonical joints have no source "
                    "joint (";
  for (size_t i = 0; i < m.missing.size(); ++i) msg += (i ? ", " : "") + m.missing[i];
  return msg + "); supply a joint map file (\"source_name canonical_name\" per line)";
}

}  // namespace

const JointMapTable& MakeHumanJointMap() {
  static const JointMapTable table = BuildMakeHuman();
  return table;
}

const JointMapTable& MixamoJointMap() {
  static const JointMapTable table = BuildMixamo();
  return table;
}

Result<JointMapTable> ParseJointMap(std::string_view text, const std::string& label) {
  JointMapTable table{label, {}};
  std::istringstream in{std::string(text)};
  std::string line;
  for (int line_no = 1; std::getline(in, line); ++line_no) {
    if (const size_t hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream fields(line);
    std::string source, canonical, extra;
    if (!(fields >> source)) continue;  // blank or comment-only line
    const auto fail = [&](const std::string& what) {
      return ImportError{ImportErrorCode::kInvalidFile, label,
                         "line " + std::to_string(line_no) + ": " + what};
    };
    if (!(fields >> canonical)) return fail("expected \"source_name canonical_name\"");
    if (fields >> extra) return fail("unexpected third field '" + extra + "'");
    const std::optional<int> joint = JointByName(canonical);
    if (!joint) return fail("'" + canonical + "' is not a canonical joint name (see joints.h)");
    table.entries.emplace_back(source, *joint);
  }
  if (table.entries.empty()) {
    return ImportError{ImportErrorCode::kInvalidFile, label, "joint map has no entries"};
  }
  return table;
}

Result<JointMapTable> LoadJointMapFile(const std::string& path) {
  std::ifstream file(path);
  if (!file) return ImportError{ImportErrorCode::kNotFound, path, "cannot open joint map file"};
  std::ostringstream text;
  text << file.rdbuf();
  return ParseJointMap(text.str(), path);
}

JointMapping ApplyJointMap(const JointMapTable& table, const std::vector<std::string>& names) {
  JointMapping m;
  m.table_name = table.name;
  m.position_source.fill(-1);
  m.canonical_of_source.assign(names.size(), -1);
  std::unordered_map<std::string_view, int> exact, stripped;
  for (int i = static_cast<int>(names.size()) - 1; i >= 0; --i) {  // first occurrence wins
    exact[names[i]] = i;
    stripped[StripNamespace(names[i])] = i;
  }
  for (const auto& [source, joint] : table.entries) {
    int index = -1;
    if (auto it = exact.find(source); it != exact.end()) {
      index = it->second;
    } else if (auto st = stripped.find(source); st != stripped.end()) {
      index = st->second;
    }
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

Result<JointMapping> ResolveJointMap(const JointMapTable& table,
                                     const std::vector<std::string>& names) {
  JointMapping m = ApplyJointMap(table, names);
  if (!m.complete()) return ImportError{ImportErrorCode::kUnmappedRig, "", MissingMessage(m)};
  return m;
}

Result<JointMapping> DetectJointMap(const std::vector<std::string>& names) {
  JointMapping best;
  for (const JointMapTable* table : {&MakeHumanJointMap(), &MixamoJointMap()}) {
    JointMapping m = ApplyJointMap(*table, names);
    if (m.coverage > best.coverage || best.table_name.empty()) best = std::move(m);
  }
  if (!best.complete()) {
    return ImportError{ImportErrorCode::kUnmappedRig, "",
                       "no built-in joint table fits (best: " + best.table_name + ", " +
                           std::to_string(best.coverage) + "/52). " + MissingMessage(best)};
  }
  return best;
}

}  // namespace aura
