// TEST DOUBLE, never linked into aura-server: a RetargetSessionEngine that "retargets" by
// echoing each source pose after a configurable delay, so the protocol tests (ordering,
// overload policies, cancellation, shutdown) can run without the real engine. Its answers
// mean nothing; only their timing and frame numbers are checked.
#pragma once

#include <atomic>
#include <chrono>
#include <memory>
#include <thread>

#include "server/retarget_engine.h"

namespace aura::server::testing {

// Counters shared by every engine a test server makes.
struct EchoCounters {
  std::atomic<int> opened{0};
  std::atomic<int> processed{0};
  std::atomic<int> cancelled{0};
};

class EchoEngineForTests final : public RetargetSessionEngine {
 public:
  EchoEngineForTests(std::chrono::milliseconds delay, std::shared_ptr<EchoCounters> counters)
      : delay_(delay), counters_(std::move(counters)) {}

  absl::Status Open(const SessionConfig& config) override {
    if (config.targets[0] == nullptr || config.targets[1] == nullptr) {
      return absl::InternalError("server passed a null target");
    }
    ++counters_->opened;
    return absl::OkStatus();
  }

  FrameOutcome Process(const SourceFrame& frame, std::stop_token stop,
                       FrameResult* out) override {
    // Sleep in small steps so that cancellation is observed as a real engine should.
    const auto until = std::chrono::steady_clock::now() + delay_;
    while (std::chrono::steady_clock::now() < until) {
      if (stop.stop_requested()) {
        ++counters_->cancelled;
        return FrameOutcome::kCancelled;
      }
      std::this_thread::sleep_for(std::chrono::microseconds(500));
    }
    for (int p = 0; p < 2; ++p) out->targets[p] = frame.sources[p].pose;
    out->diagnostics = {.interaction_points = 0, .energy = 0, .iterations = 1};
    ++counters_->processed;
    return FrameOutcome::kOk;
  }

 private:
  std::chrono::milliseconds delay_;
  std::shared_ptr<EchoCounters> counters_;
};

inline EngineFactory EchoEngineFactoryForTests(std::chrono::milliseconds delay,
                                               std::shared_ptr<EchoCounters> counters) {
  return [delay, counters]() -> absl::StatusOr<std::unique_ptr<RetargetSessionEngine>> {
    return std::make_unique<EchoEngineForTests>(delay, counters);
  };
}

}  // namespace aura::server::testing
