#include "server/pending_frames.h"

#include <cassert>

namespace aura::server {

PendingFrames::PendingFrames(const StreamPolicy& policy)
    : policy_(policy),
      ring_(policy.overload == StreamPolicy::Overload::kLatestOnly ? 1
                                                                    : policy.queue_capacity) {
  assert(!ring_.empty() && "queue capacity must be >= 1");
}

PendingFrames::PushResult PendingFrames::Push(const SourceFrame& frame) {
  if (ring_.empty()) return PushResult::kFull;  // no session yet
  if (full()) {
    if (!latest_only()) return PushResult::kFull;
    // Replace the oldest: with one slot that is the only waiting frame.
    ring_[head_] = frame;
    head_ = (head_ + 1) % static_cast<int>(ring_.size());
    ++dropped_;
    return PushResult::kReplacedOldest;
  }
  ring_[(head_ + size_) % static_cast<int>(ring_.size())] = frame;
  ++size_;
  return PushResult::kQueued;
}

bool PendingFrames::Pop(SourceFrame* out) {
  if (size_ == 0) return false;
  *out = ring_[head_];
  head_ = (head_ + 1) % static_cast<int>(ring_.size());
  --size_;
  return true;
}

int PendingFrames::Clear() {
  const int n = size_;
  size_ = 0;
  head_ = 0;
  return n;
}

}  // namespace aura::server
