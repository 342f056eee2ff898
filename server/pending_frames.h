// The frames of one stream that are decoded but not yet solved, under the stream's overload
// policy (session_validation.h StreamPolicy):
//   kLatestOnly: one slot. A new frame replaces a waiting one, which is counted as dropped:
//                a real-time client wants the newest pose, not a growing backlog.
//   kQueue:      a FIFO of queue_capacity frames; the owner stops reading while it is full
//                (gRPC flow control then slows the sender), so nothing is ever dropped.
// The ring is allocated once, when the session opens, so Push/Pop allocate nothing.
// Not thread-safe: the stream's mutex guards it.
#pragma once

#include <cstdint>
#include <vector>

#include "server/retarget_engine.h"
#include "server/session_validation.h"

namespace aura::server {

class PendingFrames {
 public:
  PendingFrames() = default;
  explicit PendingFrames(const StreamPolicy& policy);

  enum class PushResult { kQueued, kReplacedOldest, kFull };
  // kQueue: kFull (and nothing stored) when full. kLatestOnly: never kFull.
  PushResult Push(const SourceFrame& frame);
  // The oldest waiting frame, if any.
  bool Pop(SourceFrame* out);
  // Forgets every waiting frame (cancellation, shutdown); returns how many.
  int Clear();

  bool empty() const { return size_ == 0; }
  bool full() const { return size_ == static_cast<int>(ring_.size()); }
  int size() const { return size_; }
  bool latest_only() const { return policy_.overload == StreamPolicy::Overload::kLatestOnly; }
  // Frames replaced under kLatestOnly since the session opened.
  uint64_t dropped() const { return dropped_; }

 private:
  StreamPolicy policy_;
  std::vector<SourceFrame> ring_;
  int head_ = 0;  // index of the oldest frame
  int size_ = 0;
  uint64_t dropped_ = 0;
};

}  // namespace aura::server
