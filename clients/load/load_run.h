// The load itself: N concurrent Retarget streams, each at R frames/s for T seconds, started
// evenly over a ramp and offset in phase within a frame period (or aligned), all over one
// shared channel (as a game server with many players would), each stream with its own threads so that one slow stream cannot hold back the others'
// pacing. Everything is bounded: the frame count is fixed up front and every call has a
// deadline, so a run always ends by itself.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "aura/v1/retarget_service.grpc.pb.h"
#include "clients/cpp/client_channel.h"
#include "clients/cpp/latency_stats.h"
#include "core/skeleton/skeleton.h"

namespace aura::load {

struct LoadPlan {
  int streams = 4;
  double fps = 60;
  double seconds = 10;
  double ramp_seconds = 0;  // stream k opens at k * ramp / N
  // Independent clients send at unrelated instants: by default stream k also opens k / N of a
  // frame period later, so the N streams' frames are spread evenly over each period. Aligned,
  // every stream sends at the same instants: the worst-case burst for the server.
  bool align_phases = false;
  aura::v1::SessionOpen session;  // same for every stream (label suffixed with its index)
};

struct LoadResult {
  int streams = 0;
  int streams_failed = 0;            // final status not OK
  std::vector<std::string> errors;   // distinct error messages, at most a few
  int64_t frames_sent = 0;
  int64_t frames_received = 0;
  uint64_t frames_dropped = 0;       // sum over streams of the server-reported drops
  double wall_seconds = 0;           // first open -> last finish
  double achieved_fps_total = 0;     // answers per second over the wall time
  double achieved_fps_per_stream = 0;  // mean over streams of answers / stream duration
  client::LatencySummary latency;    // send -> receive, all answers of all streams
  client::LatencySummary solve;      // server's solve time per answer
  client::LatencySummary overhead;   // latency - solve per answer: transport + queueing
  aura::v1::ServerStats server_before, server_after;  // GetStats around the run
  bool server_stats_ok = false;
};

LoadResult RunLoad(const client::Connection& connection, const LoadPlan& plan,
                   const std::array<std::vector<Pose>, 2>& sources);

}  // namespace aura::load
