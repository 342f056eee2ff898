// The narrow interface between the streaming server and the per-frame retargeting engine.
//
// The server owns everything about the wire (validation, ordering, overload policy, auth,
// limits); the engine owns everything about the motion. One engine object per stream: the
// server calls Open once with a validated SessionConfig, then Process once per frame, from
// one worker thread at a time (never concurrently on one object, but not always the same
// thread). Engines share the immutable CharacterModels (shared_ptr<const>) and keep every
// per-stream buffer in themselves (model shared, workspace per stream).
//
// Everything here is plain C++: no Protobuf, no gRPC, so the engine links without them.
// (SessionOptions, core/retarget/session_options.h, is a plain struct.)
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "core/character/character_model.h"
#include "core/retarget/session_options.h"
#include "core/skeleton/skeleton.h"

namespace aura::server {

// Joint orders of position-only capture rigs (core/motion/capture_layouts.h has the maps).
enum class JointLayout { kCanonical52, kKinectV2_25, kAzureKinect32 };
inline constexpr int kMaxLayoutJoints = 52;  // the largest layout above
int JointCount(JointLayout layout);          // 52, 25 or 32

// A source actor described by measurements instead of a registered character.
struct SourceSkeletonSpec {
  JointLayout layout = JointLayout::kCanonical52;
  // Rest joint positions, metres, actor frame (+Y up, facing +Z, feet on y = 0), JointCount
  // entries; empty when bone_lengths is given instead.
  std::vector<Eigen::Vector3d> rest_positions;
  // Canonical bone lengths, metres, by child joint (root 0), along the canonical rest
  // directions; set only when rest_positions is empty.
  std::optional<std::array<double, kNumJoints>> bone_lengths;
};

// Who performs one person's source motion: a registered character or a description.
struct SourceActorSpec {
  CharacterModelPtr character;                // non-null for a registered character
  std::optional<SourceSkeletonSpec> skeleton;  // set otherwise
};

// Everything an engine needs to open a session; index 0 is person A, 1 is person B.
struct SessionConfig {
  std::array<SourceActorSpec, 2> sources;
  std::array<CharacterModelPtr, 2> targets;  // never null
  // The session's options: SessionOptions' defaults (the batch program's too), with what the
  // SessionOpen message sets (weights, frame_rate_hz, penetration_guard_rounds,
  // interaction_falloff), validated by SessionOptions::Validate.
  SessionOptions options;
  std::string label;  // for logs only
};

// One person's source pose in one frame, decoded and validated by the server: either
// rotations (every quaternion unit to 1e-12, finite) or joint positions (finite).
struct SourcePoseInput {
  enum class Kind { kRotations, kJointPositions };
  Kind kind = Kind::kRotations;
  Pose pose;  // kRotations: root position (world, metres) and 52 local rotations
  JointLayout layout = JointLayout::kCanonical52;  // kJointPositions
  int num_positions = 0;                           // == JointCount(layout)
  std::array<Eigen::Vector3d, kMaxLayoutJoints> positions;  // world, metres
};

// One frame of both people. Fixed-size so the per-frame path allocates nothing.
struct SourceFrame {
  uint64_t frame_number = 0;
  int64_t capture_time_us = 0;
  std::array<SourcePoseInput, 2> sources;
};

// Per-frame figures, reported to the client (RetargetResponse.diagnostics).
struct FrameDiagnostics {
  int interaction_points = 0;
  double energy = 0;  // eq. (8) at the returned poses
  int iterations = 0;
  double solve_time_us = 0;  // the engine's own measure of its solve
  int guarded_vertices = 0;  // penetration guard constraints added (0 when it is off)
};

// The answer to one frame: both target poses (same conventions as Pose in skeleton.h).
struct FrameResult {
  std::array<Pose, 2> targets;
  FrameDiagnostics diagnostics;
};

// Hot-path outcome: a small enum, no strings, no exceptions (statuses are for the edges).
enum class FrameOutcome {
  kOk,         // *out holds the answer
  kCancelled,  // the stop token fired; *out is unspecified and is not sent
  kFailed,     // the engine could not answer this frame; the stream ends with INTERNAL
};

class RetargetSessionEngine {
 public:
  virtual ~RetargetSessionEngine() = default;

  // Called once, on a worker thread, before any Process. May allocate and precompute
  // everything the session needs. A non-OK status ends the stream with that status (use
  // INVALID_ARGUMENT for a config the engine cannot serve, naming the field).
  virtual absl::Status Open(const SessionConfig& config) = 0;

  // One frame. `out` is the caller's, reused across frames: write every field. Should
  // allocate nothing after the first frame. Long solves should poll `stop` (cancellation,
  // deadline or shutdown) and return kCancelled when it is requested.
  virtual FrameOutcome Process(const SourceFrame& frame, std::stop_token stop,
                               FrameResult* out) = 0;
};

// Makes one engine per stream (called on a worker thread, once per session).
using EngineFactory =
    std::function<absl::StatusOr<std::unique_ptr<RetargetSessionEngine>>()>;

// The production factory is AuraEngineFactory (aura_retarget_engine.h).

}  // namespace aura::server
