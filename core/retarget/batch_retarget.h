// Batch retargeting of a two-person clip pair (what `aura-retarget` runs): read both source
// files (BVH, mapped onto the canonical skeleton, or a capture rig's joint positions, to which
// the canonical skeleton is fitted per frame), give each actor a source character, run every
// frame through a RetargetSession, write one BVH per target and the quality report.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "absl/status/statusor.h"
#include "core/retarget/session_options.h"

namespace aura {

struct BatchRequest {
  // Actor A, actor B, in one shared world frame: two BVH files, or two joint-position CSV
  // files (*.csv, core/motion/position_clip.h).
  std::array<std::string, 2> sources;
  std::array<std::string, 2> targets;     // target character names in assets_dir
  // Source characters by name; "" (default) builds a body whose bone lengths match the actor.
  std::array<std::string, 2> source_characters;
  std::string assets_dir;
  std::string out_dir;  // receives <target>.bvh per target (suffixed _a/_b if the names match)
  // BVH has no units: metres per file unit, or the actors' stature in metres (one value for
  // both, since they share a frame); neither: 1 for Aura's own canonical clips, else a
  // 1.70 m stature is assumed (and the report says so). Joint-position files: metres unless
  // told (Azure Kinect writes millimetres: 0.001); an implausible stature is an error.
  double source_scale = 0;
  double source_height_m = 0;
  int max_frames = 0;   // 0: all
  int frame_step = 1;   // use every n-th source frame
  // The session's options, at the defaults a stream gets too (session_options.h), so the
  // same input and options give the same output either way. frame_time_s is the clips'
  // (times frame_step) and measure_interaction_error is on whatever they say.
  SessionOptions session;
};

struct BatchResult {
  nlohmann::json report;  // run description + the metrics::RetargetReport keys
  std::array<std::string, 2> output_bvh;
};

using BatchProgressFn = std::function<void(std::string_view)>;

absl::StatusOr<BatchResult> RunBatchRetarget(const BatchRequest& request,
                                             const BatchProgressFn& progress = nullptr);

}  // namespace aura
