// One Retarget stream driven to completion: a writer thread sends the session message and then
// the source frames (paced at a frame rate, or as fast as gRPC flow control allows), while the
// calling thread reads the answers. Shared by aura-client (one stream, keeps the poses) and
// aura-load (many streams, keeps only the figures).
//
// Latency is send -> receive on this process's steady clock: capture_time_us carries the send
// instant and the server echoes it (it never interprets it), so no per-frame map is needed.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <vector>

#include "absl/status/status.h"
#include "aura/v1/retarget_service.grpc.pb.h"
#include "clients/cpp/client_channel.h"
#include "core/skeleton/skeleton.h"

namespace aura::client {

struct StreamPlan {
  // Frames to send; the source clip is cycled when longer than it (load runs).
  int64_t frames = 0;
  double fps = 30;  // pacing rate; <= 0: as fast as possible
  // Whole-stream deadline from the moment it opens.
  std::chrono::milliseconds deadline = std::chrono::minutes(10);
  bool keep_poses = false;  // store every answer (aura-client); off for load
  // Stop sending after this many frames and cancel the call (a client that goes away
  // mid-stream); < 0: never.
  int64_t cancel_after = -1;
  // Set by another thread to stop sending early and close the stream cleanly.
  const std::atomic<bool>* stop = nullptr;
};

struct StreamAnswer {
  uint64_t frame_number = 0;
  std::array<Pose, 2> targets;
};

struct StreamOutcome {
  absl::Status status;  // the call's final status (OK when the server finished cleanly)
  int64_t sent = 0;
  int64_t received = 0;
  uint64_t frames_dropped = 0;      // the last answer's diagnostics (server-side count)
  uint64_t guarded_vertices = 0;    // summed over the answers' diagnostics
  std::vector<double> latency_us;   // one per answer: receive - send
  std::vector<double> solve_us;     // one per answer: the server's solve time
  std::vector<StreamAnswer> answers;  // keep_poses only
  double seconds = 0;               // open -> finish, wall time
};

// `session` is sent first; `sources` are both actors' poses (same length), frame i of the
// stream carrying sources[*][i % size].
StreamOutcome RunPoseStream(const Connection& connection, aura::v1::Retargeter::Stub& stub,
                            const aura::v1::SessionOpen& session,
                            const std::array<std::vector<Pose>, 2>& sources,
                            const StreamPlan& plan);

}  // namespace aura::client
