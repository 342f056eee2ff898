#include "clients/load/load_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "absl/strings/str_cat.h"
#include "clients/cpp/pose_stream.h"

namespace aura::load {
namespace {

using Clock = std::chrono::steady_clock;
constexpr size_t kMaxDistinctErrors = 5;

bool FetchStats(const client::Connection& connection, aura::v1::Retargeter::Stub& stub,
                aura::v1::ServerStats* out) {
  auto ctx = connection.Context(std::chrono::seconds(10));
  return stub.GetStats(ctx.get(), {}, out).ok();
}

}  // namespace

LoadResult RunLoad(const client::Connection& connection, const LoadPlan& plan,
                   const std::array<std::vector<Pose>, 2>& sources) {
  auto stub = aura::v1::Retargeter::NewStub(connection.channel());
  LoadResult result;
  result.streams = plan.streams;
  result.server_stats_ok = FetchStats(connection, *stub, &result.server_before);

  client::StreamPlan stream_plan;
  stream_plan.frames = static_cast<int64_t>(std::llround(plan.fps * plan.seconds));
  stream_plan.fps = plan.fps;
  // Generous but finite: the stream's own length, the ramp, and time to drain a queue.
  stream_plan.deadline = std::chrono::milliseconds(
      static_cast<int64_t>(1e3 * (plan.seconds + plan.ramp_seconds + 30)));

  std::vector<client::StreamOutcome> outcomes(static_cast<size_t>(plan.streams));
  std::vector<std::thread> threads;
  const auto start = Clock::now();
  for (int k = 0; k < plan.streams; ++k) {
    const double phase_s = plan.align_phases ? 0.0 : k / (plan.streams * plan.fps);
    const auto opens_at = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
                                      plan.ramp_seconds * k / plan.streams + phase_s));
    threads.emplace_back([&, k, opens_at] {
      std::this_thread::sleep_until(opens_at);
      aura::v1::SessionOpen session = plan.session;
      session.set_label(absl::StrCat(plan.session.label(), "-", k));
      outcomes[k] = client::RunPoseStream(connection, *stub, session, sources, stream_plan);
    });
  }
  for (std::thread& t : threads) t.join();
  result.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();

  std::vector<double> latency, solve, overhead;
  double fps_sum = 0;
  for (const client::StreamOutcome& o : outcomes) {
    if (!o.status.ok()) {
      ++result.streams_failed;
      const std::string message(o.status.ToString());
      if (result.errors.size() < kMaxDistinctErrors &&
          std::find(result.errors.begin(), result.errors.end(), message) == result.errors.end()) {
        result.errors.push_back(message);
      }
    }
    result.frames_sent += o.sent;
    result.frames_received += o.received;
    result.frames_dropped += o.frames_dropped;
    if (o.seconds > 0) fps_sum += o.received / o.seconds;
    latency.insert(latency.end(), o.latency_us.begin(), o.latency_us.end());
    solve.insert(solve.end(), o.solve_us.begin(), o.solve_us.end());
    for (size_t i = 0; i < o.latency_us.size(); ++i) overhead.push_back(o.latency_us[i] - o.solve_us[i]);
  }
  result.achieved_fps_total = result.wall_seconds > 0 ? result.frames_received / result.wall_seconds : 0;
  result.achieved_fps_per_stream = plan.streams > 0 ? fps_sum / plan.streams : 0;
  result.latency = client::Summarize(std::move(latency));
  result.solve = client::Summarize(std::move(solve));
  result.overhead = client::Summarize(std::move(overhead));
  result.server_stats_ok = FetchStats(connection, *stub, &result.server_after) && result.server_stats_ok;
  return result;
}

}  // namespace aura::load
