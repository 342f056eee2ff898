#include "server/stream_registry.h"

#include <vector>

namespace aura::server {

StreamRegistry::AddResult StreamRegistry::Add(LiveStream* stream) {
  std::lock_guard lock(mu_);
  if (shutting_down_) return AddResult::kShuttingDown;
  if (static_cast<int>(streams_.size()) >= max_streams_) return AddResult::kFull;
  streams_.insert(stream);
  return AddResult::kAdded;
}

void StreamRegistry::Remove(LiveStream* stream) {
  std::lock_guard lock(mu_);
  streams_.erase(stream);
  if (streams_.empty()) emptied_.notify_all();
}

void StreamRegistry::WaitUntilEmpty(std::chrono::steady_clock::time_point deadline) {
  std::unique_lock lock(mu_);
  emptied_.wait_until(lock, deadline, [this] { return streams_.empty(); });
}

int StreamRegistry::size() const {
  std::lock_guard lock(mu_);
  return static_cast<int>(streams_.size());
}

void StreamRegistry::ForEach(const std::function<void(LiveStream&)>& fn) {
  std::vector<LiveStream*> held;
  {
    std::lock_guard lock(mu_);
    held.reserve(streams_.size());
    // A registered stream has not run OnDone yet, so its count is > 0 and Ref is safe.
    for (LiveStream* s : streams_) {
      s->Ref();
      held.push_back(s);
    }
  }
  for (LiveStream* s : held) {
    fn(*s);
    s->Unref();
  }
}

void StreamRegistry::BeginShutdown() {
  {
    std::lock_guard lock(mu_);
    shutting_down_ = true;
  }
  ForEach([](LiveStream& s) { s.BeginShutdown(); });
}

}  // namespace aura::server
