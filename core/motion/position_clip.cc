#include "core/motion/position_clip.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"

namespace aura {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

absl::Status Error(const std::string& path, int line, const std::string& message) {
  return absl::InvalidArgumentError(absl::StrCat(path, ":", line, ": ", message));
}

// (absl's string_view is not std's in Debian's build, so these two are ours.)
std::string_view Trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> SplitCommas(std::string_view s) {
  std::vector<std::string_view> out;
  for (size_t start = 0;;) {
    const size_t comma = s.find(',', start);
    out.push_back(Trim(s.substr(start, comma == std::string_view::npos ? s.npos : comma - start)));
    if (comma == std::string_view::npos) return out;
    start = comma + 1;
  }
}

// "-" and "_" alike, case-insensitive: "kinect-v2" finds "kinect_v2".
std::string LayoutKey(std::string name) {
  std::replace(name.begin(), name.end(), '-', '_');
  for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return name;
}

int JointIndex(const PositionLayout& layout, std::string_view name) {
  for (size_t j = 0; j < layout.joint_names.size(); ++j)
    if (layout.joint_names[j] == name) return static_cast<int>(j);
  return -1;
}

// One column of the header: which rig joint and which axis.
struct Column {
  int joint = -1;
  int axis = 0;
};

// Parses "Joint.x" style names; returns the layout knowing every joint, or an error.
absl::StatusOr<const PositionLayout*> LayoutOfHeader(const std::vector<std::string>& joints,
                                                     const std::string& path) {
  for (const PositionLayout* layout : BuiltInPositionLayouts()) {
    bool all = true;
    for (const std::string& j : joints) all = all && JointIndex(*layout, j) >= 0;
    if (all) return layout;
  }
  // Name the first joint no layout knows, or say the names mix layouts.
  for (const std::string& j : joints) {
    bool known = false;
    for (const PositionLayout* layout : BuiltInPositionLayouts()) known |= JointIndex(*layout, j) >= 0;
    if (!known) {
      std::vector<std::string> names;
      for (const PositionLayout* layout : BuiltInPositionLayouts()) names.push_back(layout->name);
      return Error(path, 1, absl::StrCat("joint \"", j, "\" is in no built-in layout (",
                                         absl::StrJoin(names, ", "), ")"));
    }
  }
  return Error(path, 1, "the header mixes joints of different layouts");
}

bool ParseNumber(std::string_view field, double* out) {
  field = Trim(field);
  if (field.empty() || field == "nan" || field == "NaN" || field == "NAN") {
    *out = kNaN;
    return true;
  }
  // from_chars does not take a leading '+'.
  if (field.front() == '+') field.remove_prefix(1);
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), *out);
  return ec == std::errc() && end == field.data() + field.size() && std::isfinite(*out);
}

}  // namespace

std::span<const PositionLayout* const> BuiltInPositionLayouts() {
  static const PositionLayout* const layouts[] = {&KinectV2Layout(), &AzureKinectLayout()};
  return layouts;
}

absl::StatusOr<const PositionLayout*> FindPositionLayout(const std::string& name) {
  std::vector<std::string> names;
  for (const PositionLayout* layout : BuiltInPositionLayouts()) {
    if (LayoutKey(layout->name) == LayoutKey(name)) return layout;
    names.push_back(layout->name);
  }
  return absl::NotFoundError(absl::StrCat("no capture layout \"", name, "\" (built in: ",
                                          absl::StrJoin(names, ", "), ")"));
}

absl::StatusOr<PositionClip> ReadPositionCsv(const std::string& path, double scale) {
  if (!(scale > 0) || !std::isfinite(scale))
    return absl::InvalidArgumentError(absl::StrCat(path, ": scale must be positive, got ", scale));
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrCat(path, ": cannot open"));
  PositionClip clip;
  std::vector<Column> columns;
  std::string line;
  int line_number = 0;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string_view stripped = Trim(line);
    if (stripped.empty() || stripped.front() == '#') continue;
    const std::vector<std::string_view> fields = SplitCommas(stripped);
    if (!have_header) {
      if (fields[0] != "time_s")
        return Error(path, line_number, "the header must start with time_s");
      std::vector<std::string> joints;
      std::vector<std::pair<std::string, int>> named;
      for (size_t c = 1; c < fields.size(); ++c) {
        const std::string_view f = fields[c];
        const size_t dot = f.rfind('.');
        const std::string_view axis = dot == std::string_view::npos ? "" : f.substr(dot + 1);
        if (axis != "x" && axis != "y" && axis != "z")
          return Error(path, line_number,
                       absl::StrCat("column ", c + 1, " (\"", std::string(f), "\") is not JOINT.x, .y or .z"));
        named.emplace_back(std::string(f.substr(0, dot)), axis[0] - 'x');
        if (std::find(joints.begin(), joints.end(), named.back().first) == joints.end())
          joints.push_back(named.back().first);
      }
      if (joints.empty()) return Error(path, line_number, "the header names no joint");
      absl::StatusOr<const PositionLayout*> layout = LayoutOfHeader(joints, path);
      if (!layout.ok()) return layout.status();
      clip.layout = *layout;
      std::vector<int> seen(3 * clip.layout->joint_names.size(), 0);
      for (const auto& [joint, axis] : named) {
        const int j = JointIndex(*clip.layout, joint);
        if (seen[3 * j + axis]++)
          return Error(path, line_number, absl::StrCat("column ", joint, ".", std::string(1, char('x' + axis)),
                                                       " appears twice"));
        columns.push_back({j, axis});
      }
      for (size_t j = 0; j < clip.layout->joint_names.size(); ++j) {
        const int axes = seen[3 * j] + seen[3 * j + 1] + seen[3 * j + 2];
        if (axes != 0 && axes != 3)
          return Error(path, line_number, absl::StrCat("joint ", clip.layout->joint_names[j],
                                                       " lacks one of its x, y, z columns"));
      }
      have_header = true;
      continue;
    }
    if (fields.size() != columns.size() + 1)
      return Error(path, line_number, absl::StrFormat("%d fields, the header has %d",
                                                      fields.size(), columns.size() + 1));
    double t = 0;
    if (!ParseNumber(fields[0], &t) || std::isnan(t))
      return Error(path, line_number, absl::StrCat("time \"", std::string(fields[0]), "\" is not a number"));
    if (!clip.times_s.empty() && !(t > clip.times_s.back()))
      return Error(path, line_number, absl::StrCat("time ", t, " s does not increase (previous ",
                                                   clip.times_s.back(), " s)"));
    JointPositionFrame frame = JointPositionFrame::Constant(
        static_cast<Eigen::Index>(clip.layout->joint_names.size()), 3, kNaN);
    for (size_t c = 0; c < columns.size(); ++c) {
      double v = 0;
      if (!ParseNumber(fields[c + 1], &v))
        return Error(path, line_number, absl::StrCat("column ", c + 2, " (\"",
                                                     std::string(fields[c + 1]),
                                                     "\") is not a number"));
      frame(columns[c].joint, columns[c].axis) = v * scale;
    }
    // A joint with any coordinate missing is untracked in this frame.
    for (Eigen::Index j = 0; j < frame.rows(); ++j)
      if (frame.row(j).hasNaN()) frame.row(j).setConstant(kNaN);
    clip.times_s.push_back(t);
    clip.frames.push_back(std::move(frame));
  }
  if (!have_header) return Error(path, line_number, "no header line (time_s,JOINT.x,...)");
  if (clip.frames.size() < 2) return Error(path, line_number, "fewer than two frames");
  std::vector<double> steps;
  for (size_t f = 1; f < clip.times_s.size(); ++f) steps.push_back(clip.times_s[f] - clip.times_s[f - 1]);
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  clip.frame_time_s = steps[steps.size() / 2];
  // Rigs drop frames; the clip is treated as evenly timed, so say when it is not.
  int uneven = 0;
  for (size_t f = 1; f < clip.times_s.size(); ++f)
    uneven += std::abs(clip.times_s[f] - clip.times_s[f - 1] - clip.frame_time_s) > 0.5 * clip.frame_time_s;
  if (uneven > 0)
    clip.warnings.push_back(absl::StrFormat(
        "%d of %d frame steps differ from the median %.4f s by more than half; frames are "
        "used as if evenly timed", uneven, clip.times_s.size() - 1, clip.frame_time_s));
  return clip;
}

absl::Status WritePositionCsv(const PositionClip& clip, const std::string& path) {
  if (!clip.layout) return absl::InvalidArgumentError("WritePositionCsv: clip has no layout");
  std::ofstream out(path, std::ios::binary);
  if (!out) return absl::UnavailableError(absl::StrCat(path, ": cannot write"));
  out << "# joint positions, " << clip.layout->name << " layout, metres, Y up, floor at y = 0\n";
  out << "time_s";
  for (const std::string& name : clip.layout->joint_names)
    out << ',' << name << ".x," << name << ".y," << name << ".z";
  out << '\n';
  char buf[32];
  for (size_t f = 0; f < clip.frames.size(); ++f) {
    const double t = f < clip.times_s.size() ? clip.times_s[f] : f * clip.frame_time_s;
    std::snprintf(buf, sizeof buf, "%.6f", t);
    out << buf;
    for (Eigen::Index j = 0; j < clip.frames[f].rows(); ++j)
      for (int k = 0; k < 3; ++k) {
        out << ',';
        const double v = clip.frames[f](j, k);
        if (std::isnan(v)) continue;
        std::snprintf(buf, sizeof buf, "%.6f", v);
        out << buf;
      }
    out << '\n';
  }
  out.flush();
  if (!out) return absl::UnavailableError(absl::StrCat(path, ": write failed"));
  return absl::OkStatus();
}

PositionClip PositionClipFromPoses(const PositionLayout& layout, const Skeleton& skeleton,
                                   std::span<const Pose> poses, double frame_time_s) {
  PositionClip clip;
  clip.layout = &layout;
  clip.frame_time_s = frame_time_s;
  JointTransforms fk;
  for (size_t f = 0; f < poses.size(); ++f) {
    ForwardKinematics(skeleton, poses[f], &fk);
    JointPositionFrame frame(static_cast<Eigen::Index>(layout.joint_names.size()), 3);
    for (size_t j = 0; j < layout.canonical.size(); ++j) {
      if (layout.canonical[j] < 0) frame.row(j).setConstant(kNaN);
      else frame.row(j) = fk.world_position[layout.canonical[j]].transpose();
    }
    clip.times_s.push_back(f * frame_time_s);
    clip.frames.push_back(std::move(frame));
  }
  return clip;
}

}  // namespace aura
