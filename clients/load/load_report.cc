#include "clients/load/load_report.h"

#include <cmath>

#include "absl/strings/str_format.h"

namespace aura::load {
namespace {

double Round(double v, double unit) { return std::round(v / unit) * unit; }

}  // namespace

nlohmann::json LoadJson(const LoadPlan& plan, const std::string& target, const std::string& scene,
                        const LoadResult& r) {
  nlohmann::json j;
  j["target"] = target;
  j["scene"] = scene;
  j["policy"] = plan.session.overload_policy() == aura::v1::QUEUE ? "queue" : "latest";
  j["targets"] = {plan.session.target_a(), plan.session.target_b()};
  j["streams"] = plan.streams;
  j["fps_per_stream"] = plan.fps;
  j["seconds"] = plan.seconds;
  j["ramp_seconds"] = plan.ramp_seconds;
  j["phases"] = plan.align_phases ? "aligned" : "spread";
  j["wall_seconds"] = Round(r.wall_seconds, 0.001);
  j["frames_sent"] = r.frames_sent;
  j["frames_received"] = r.frames_received;
  j["frames_dropped"] = r.frames_dropped;
  j["achieved_fps_total"] = Round(r.achieved_fps_total, 0.01);
  j["achieved_fps_per_stream"] = Round(r.achieved_fps_per_stream, 0.01);
  j["errors"] = r.streams_failed;
  j["error_messages"] = r.errors;
  j["latency_ms"] = client::ToJson(r.latency);
  j["client_seen_solve_ms"] = client::ToJson(r.solve);
  j["overhead_ms"] = client::ToJson(r.overhead);
  if (r.server_stats_ok) {
    const aura::v1::ServerStats& s = r.server_after;
    j["server"] = {
        {"solve_p50_ms", Round(s.solve_p50_us() / 1e3, 0.001)},
        {"solve_p99_ms", Round(s.solve_p99_us() / 1e3, 0.001)},
        {"frames_processed_during_run", s.frames_processed() - r.server_before.frames_processed()},
        {"frames_dropped_during_run", s.frames_dropped() - r.server_before.frames_dropped()},
        {"streams_rejected_during_run", s.streams_rejected() - r.server_before.streams_rejected()},
        {"active_streams_after", s.active_streams()},
        {"uptime_s", Round(s.uptime_s(), 0.1)}};
  } else {
    j["server"] = nullptr;  // GetStats failed: the server is down or refuses us
  }
  return j;
}

std::string LoadTable(const nlohmann::json& j) {
  std::string out = absl::StrFormat(
      "aura-load: %d streams x %.0f fps x %.0f s (%s, %s policy) against %s\n",
      j["streams"].get<int>(), j["fps_per_stream"].get<double>(), j["seconds"].get<double>(),
      j["scene"].get<std::string>(), j["policy"].get<std::string>(), j["target"].get<std::string>());
  out += absl::StrFormat("  %-26s %9s %9s %9s %9s %9s\n", "ms", "p50", "p95", "p99", "max", "mean");
  for (const char* key : {"latency_ms", "client_seen_solve_ms", "overhead_ms"}) {
    const nlohmann::json& l = j[key];
    out += absl::StrFormat("  %-26s %9.3f %9.3f %9.3f %9.3f %9.3f\n", key, l["p50_ms"].get<double>(),
                           l["p95_ms"].get<double>(), l["p99_ms"].get<double>(),
                           l["max_ms"].get<double>(), l["mean_ms"].get<double>());
  }
  out += absl::StrFormat(
      "  frames sent %lld, answered %lld, dropped %llu; achieved %.1f fps total, %.1f per "
      "stream; errors %d\n",
      j["frames_sent"].get<long long>(), j["frames_received"].get<long long>(),
      j["frames_dropped"].get<unsigned long long>(), j["achieved_fps_total"].get<double>(),
      j["achieved_fps_per_stream"].get<double>(), j["errors"].get<int>());
  for (const auto& e : j["error_messages"]) out += "  error: " + e.get<std::string>() + "\n";
  if (!j["server"].is_null()) {
    out += absl::StrFormat("  server: solve p50 %.3f ms, p99 %.3f ms, %llu processed, %llu dropped\n",
                           j["server"]["solve_p50_ms"].get<double>(),
                           j["server"]["solve_p99_ms"].get<double>(),
                           j["server"]["frames_processed_during_run"].get<unsigned long long>(),
                           j["server"]["frames_dropped_during_run"].get<unsigned long long>());
  } else {
    out += "  server: GetStats failed after the run\n";
  }
  return out;
}

}  // namespace aura::load
