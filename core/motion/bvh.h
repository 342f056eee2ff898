// BVH (Biovision hierarchy) motion files: reading, validating and writing.
//
// A clip keeps what the file says, in the file's units (often centimetres, inches or an
// arbitrary unit; see bvh_joint_mapping.h for the scale to metres) and in degrees. Converting to
// rotations is bvh_pose.h's job, mapping onto the canonical skeleton bvh_joint_mapping.h's.
//
// The reader accepts what real exporters write: CRLF or LF, tabs or spaces, trailing blanks,
// any channel order per joint, 3 or 6 channels on any joint (positions on non-root joints),
// "End Site" blocks, names with spaces, a leading '+' on numbers. A header frame count that is
// off by one from the data lines is accepted with a warning in BvhClip::warnings (the data
// wins); everything else that is wrong is an INVALID_ARGUMENT status naming the file and line.
#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace aura {

enum class BvhChannel { kXposition, kYposition, kZposition, kXrotation, kYrotation, kZrotation };

// "Xposition", ... as BVH spells them.
std::string_view BvhChannelName(BvhChannel channel);
inline bool IsRotationChannel(BvhChannel c) { return c >= BvhChannel::kXrotation; }

struct BvhJoint {
  std::string name;
  int parent = -1;  // index into BvhClip::joints; -1 for the root
  // Position of this joint in its parent's frame at rest, file units. The root's is usually
  // zero (its position channels carry the world position).
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  std::vector<BvhChannel> channels;  // in file order; also the Euler order (bvh_pose.h)
  int first_channel = 0;             // column of channels[0] in BvhClip::frames
  bool has_end_site = false;
  Eigen::Vector3d end_site = Eigen::Vector3d::Zero();  // "End Site" offset, this joint's frame
};

struct BvhClip {
  // Depth-first order as in the file: every parent precedes its children, joint 0 is the root.
  std::vector<BvhJoint> joints;
  double frame_time_s = 0.0;
  // #frames x #channels, one row per frame; columns follow the joints' channels in joint
  // order (BvhJoint::first_channel). Positions in file units, angles in degrees.
  Eigen::MatrixXd frames;
  // Problems the reader tolerated, e.g. a header frame count off by one.
  std::vector<std::string> warnings;

  int NumChannels() const;
  int NumFrames() const { return static_cast<int>(frames.rows()); }
  int JointIndex(std::string_view name) const;  // -1 if absent
  std::vector<std::vector<int>> Children() const;
};

// Parses BVH text. `label` (usually the path) prefixes every error and warning message.
absl::StatusOr<BvhClip> ParseBvh(std::string_view text, std::string_view label);
// Reads and parses a file; NOT_FOUND if it cannot be opened.
absl::StatusOr<BvhClip> ReadBvhFile(const std::string& path);

// Checks the invariants above (parents precede children, one root, depth-first order,
// channel columns consistent with `frames`, finite values, positive frame time).
absl::Status ValidateBvhClip(const BvhClip& clip);

// BVH text for a valid clip, tab-indented, LF line ends. Numbers are written in the shortest
// form that parses back to the same double, so ParseBvh(WriteBvh(c)) == c exactly.
absl::StatusOr<std::string> WriteBvh(const BvhClip& clip);
absl::Status WriteBvhFile(const BvhClip& clip, const std::string& path);

}  // namespace aura
