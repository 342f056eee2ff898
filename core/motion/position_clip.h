// A recorded clip of one actor's joint positions from a position-only capture rig (Kinect v2,
// Azure Kinect: capture_layouts.h), and its file format, "joint-position CSV":
//
//   # any number of comment lines
//   time_s,SpineBase.x,SpineBase.y,SpineBase.z,SpineMid.x,...
//   0.0000,0.012,0.931,0.104,0.015,1.162,0.098,...
//
// - The header names the time column (time_s, seconds) and then x, y, z columns of rig joints
//   by their layout names, in any order and any subset; the layout is the one that knows every
//   named joint (Kinect v2 names are CamelCase, Azure Kinect's UPPER_CASE).
// - One row per frame, times strictly increasing; the frame time is the median step.
// - An empty field or "nan" marks a joint the rig did not track in that frame (the whole joint
//   is then untracked for the frame); a joint absent from the header is never tracked.
// - Positions in one shared world frame of both actors, Y up, the floor at y = 0 (Aura's
//   convention, skeleton.h); in metres unless the reader is told a scale (Azure Kinect
//   writes millimetres: scale 0.001).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "core/motion/capture_layouts.h"
#include "core/motion/skeleton_from_positions.h"
#include "core/skeleton/skeleton.h"

namespace aura {

struct PositionClip {
  const PositionLayout* layout = nullptr;  // a built-in layout (KinectV2Layout(), ...)
  std::vector<double> times_s;             // per frame
  std::vector<JointPositionFrame> frames;  // per frame: layout size x 3, NaN rows untracked
  double frame_time_s = 0;
  std::vector<std::string> warnings;
};

// The built-in layouts, and the one named (kinect_v2, azure_kinect; "-" and "_" alike).
std::span<const PositionLayout* const> BuiltInPositionLayouts();
absl::StatusOr<const PositionLayout*> FindPositionLayout(const std::string& name);

// Positions are multiplied by scale_m_per_unit. Errors (INVALID_ARGUMENT, NOT_FOUND for a
// missing file) name the file, and the line and column where it applies.
absl::StatusOr<PositionClip> ReadPositionCsv(const std::string& path, double scale_m_per_unit = 1);
absl::Status WritePositionCsv(const PositionClip& clip, const std::string& path);

// What a rig of `layout` would record of `poses` on `skeleton` (world joint positions at the
// layout's canonical joints; rig joints with no canonical joint untracked): for authored
// scenes and tests.
PositionClip PositionClipFromPoses(const PositionLayout& layout, const Skeleton& skeleton,
                                   std::span<const Pose> poses, double frame_time_s);

}  // namespace aura
