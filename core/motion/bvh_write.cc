// Validation and writing of BVH clips (the reader is bvh.cc).
#include <charconv>
#include <fstream>

#include "absl/strings/str_cat.h"
#include "core/motion/bvh.h"

namespace aura {
namespace {

// Debian's Abseil has its own string_view; std::string_view does not convert implicitly.
inline absl::string_view Av(std::string_view s) { return {s.data(), s.size()}; }

// Shortest text that parses back to exactly `v` (std::to_chars round-trip guarantee).
std::string Num(double v) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), v);
  return std::string(buffer, result.ptr);
}

}  // namespace

absl::Status ValidateBvhClip(const BvhClip& clip) {
  if (clip.joints.empty()) return absl::InvalidArgumentError("BVH clip has no joints");
  if (!(clip.frame_time_s > 0)) return absl::InvalidArgumentError("frame time must be positive");
  int column = 0;
  for (size_t j = 0; j < clip.joints.size(); ++j) {
    const BvhJoint& joint = clip.joints[j];
    const int p = joint.parent;
    if ((j == 0) != (p < 0) || p >= static_cast<int>(j)) {
      return absl::InvalidArgumentError(absl::StrCat("joint '", joint.name, "': bad parent"));
    }
    // Depth-first: the parent is the previous joint or one of its ancestors.
    int a = static_cast<int>(j) - 1;
    while (j > 0 && a >= 0 && a != p) a = clip.joints[a].parent;
    if (j > 0 && a != p) {
      return absl::InvalidArgumentError(
          absl::StrCat("joint '", joint.name, "' breaks depth-first order"));
    }
    if (joint.first_channel != column || joint.channels.size() > 6 || joint.name.empty()) {
      return absl::InvalidArgumentError(absl::StrCat("joint '", joint.name, "': bad channels"));
    }
    column += static_cast<int>(joint.channels.size());
  }
  if (clip.frames.cols() != column && clip.frames.rows() > 0) {
    return absl::InvalidArgumentError(absl::StrCat("frames have ", clip.frames.cols(),
                                                   " columns, the joints ", column, " channels"));
  }
  if (!clip.frames.allFinite()) return absl::InvalidArgumentError("non-finite frame value");
  return absl::OkStatus();
}

absl::StatusOr<std::string> WriteBvh(const BvhClip& clip) {
  if (absl::Status s = ValidateBvhClip(clip); !s.ok()) return s;
  std::string out = "HIERARCHY\n";
  const std::vector<std::vector<int>> children = clip.Children();
  auto write = [&](auto&& self, int j, int depth) -> void {
    const BvhJoint& joint = clip.joints[j];
    const std::string indent(depth, '\t');
    absl::StrAppend(&out, indent, j == 0 ? "ROOT " : "JOINT ", joint.name, "\n", indent, "{\n");
    const Eigen::Vector3d& o = joint.offset;
    absl::StrAppend(&out, indent, "\tOFFSET ", Num(o.x()), " ", Num(o.y()), " ", Num(o.z()), "\n");
    absl::StrAppend(&out, indent, "\tCHANNELS ", joint.channels.size());
    for (BvhChannel c : joint.channels) absl::StrAppend(&out, " ", Av(BvhChannelName(c)));
    out += "\n";
    for (int c : children[j]) self(self, c, depth + 1);
    if (joint.has_end_site) {
      const Eigen::Vector3d& e = joint.end_site;
      absl::StrAppend(&out, indent, "\tEnd Site\n", indent, "\t{\n", indent, "\t\tOFFSET ",
                      Num(e.x()), " ", Num(e.y()), " ", Num(e.z()), "\n", indent, "\t}\n");
    }
    absl::StrAppend(&out, indent, "}\n");
  };
  write(write, 0, 0);
  absl::StrAppend(&out, "MOTION\nFrames: ", clip.frames.rows(),
                  "\nFrame Time: ", Num(clip.frame_time_s), "\n");
  for (Eigen::Index f = 0; f < clip.frames.rows(); ++f) {
    for (Eigen::Index c = 0; c < clip.frames.cols(); ++c) {
      absl::StrAppend(&out, c == 0 ? "" : " ", Num(clip.frames(f, c)));
    }
    out += "\n";
  }
  return out;
}

absl::Status WriteBvhFile(const BvhClip& clip, const std::string& path) {
  absl::StatusOr<std::string> text = WriteBvh(clip);
  if (!text.ok()) return text.status();
  std::ofstream out(path, std::ios::binary);
  if (!out || !(out << *text) || !out.flush()) {
    return absl::PermissionDeniedError(absl::StrCat(path, ": cannot write"));
  }
  return absl::OkStatus();
}

}  // namespace aura
