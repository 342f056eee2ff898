// The open Retarget streams of a server: enforces the concurrent-stream limit, and lets the
// housekeeper (idle timeouts) and shutdown reach every live stream without racing its OnDone.
//
// Lifetime: a stream is reference-counted (LiveStream::Ref/Unref); the registry takes a ref
// under its mutex, releases the mutex, and only then calls into the stream, so a stream may
// finish (and run OnDone, which removes it here) from inside that call without deadlock.
#pragma once

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <unordered_set>

namespace aura::server {

class LiveStream {
 public:
  virtual void Ref() = 0;
  virtual void Unref() = 0;  // the last Unref deletes the stream
  // End the stream with DEADLINE_EXCEEDED if it has waited for the client longer than this.
  virtual void CheckIdle(std::chrono::steady_clock::time_point now,
                         std::chrono::milliseconds timeout) = 0;
  // Finish the current frame, answer it, and end with UNAVAILABLE.
  virtual void BeginShutdown() = 0;

 protected:
  ~LiveStream() = default;
};

class StreamRegistry {
 public:
  explicit StreamRegistry(int max_streams) : max_streams_(max_streams) {}

  enum class AddResult { kAdded, kFull, kShuttingDown };
  AddResult Add(LiveStream* stream);
  void Remove(LiveStream* stream);
  int size() const;
  int max_streams() const { return max_streams_; }

  // Calls fn on every live stream, each held by a ref for the duration of the call.
  void ForEach(const std::function<void(LiveStream&)>& fn);
  // Refuses new streams from now on and asks every open one to wind down.
  void BeginShutdown();
  // Blocks until no stream is open or `deadline` passes.
  void WaitUntilEmpty(std::chrono::steady_clock::time_point deadline);

 private:
  const int max_streams_;
  mutable std::mutex mu_;
  std::condition_variable emptied_;
  std::unordered_set<LiveStream*> streams_;
  bool shutting_down_ = false;
};

}  // namespace aura::server
