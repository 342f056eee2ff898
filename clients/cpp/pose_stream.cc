#include "clients/cpp/pose_stream.h"

#include <thread>

#include "absl/strings/str_cat.h"
#include "clients/cpp/characters.h"

namespace aura::client {
namespace {

using Clock = std::chrono::steady_clock;

int64_t NowUs() {
  return std::chrono::duration_cast<std::chrono::microseconds>(Clock::now().time_since_epoch())
      .count();
}

// Sends the session and the frames; returns the number of frames written. Runs on its own
// thread because a blocking Write (QUEUE policy, flow control) must not stop the reads.
int64_t SendFrames(grpc::ClientReaderWriter<aura::v1::RetargetRequest, aura::v1::RetargetResponse>& call,
                   grpc::ClientContext& ctx, const aura::v1::SessionOpen& session,
                   const std::array<std::vector<Pose>, 2>& sources, const StreamPlan& plan) {
  aura::v1::RetargetRequest request;
  *request.mutable_session() = session;
  if (!call.Write(request)) return 0;
  const size_t clip_frames = sources[0].size();
  const auto start = Clock::now();
  const auto period = plan.fps > 0 ? std::chrono::duration<double>(1.0 / plan.fps)
                                   : std::chrono::duration<double>(0);
  aura::v1::SourceFrame* frame = request.mutable_frame();  // reused: no per-frame allocation
  int64_t sent = 0;
  for (int64_t i = 0; i < plan.frames; ++i) {
    if (plan.stop && plan.stop->load(std::memory_order_relaxed)) break;
    if (plan.cancel_after >= 0 && i >= plan.cancel_after) {
      ctx.TryCancel();  // vanish without closing: what a crashed or killed client looks like
      return sent;
    }
    if (plan.fps > 0) {
      std::this_thread::sleep_until(start + std::chrono::duration_cast<Clock::duration>(period * i));
    }
    const size_t f = static_cast<size_t>(i) % clip_frames;
    SourcePoseToProto(sources[0][f], frame->mutable_source_a());
    SourcePoseToProto(sources[1][f], frame->mutable_source_b());
    frame->set_frame_number(static_cast<uint64_t>(i));
    frame->set_capture_time_us(NowUs());
    if (!call.Write(request)) break;  // the server ended the call; Finish() says why
    ++sent;
  }
  call.WritesDone();
  return sent;
}

}  // namespace

StreamOutcome RunPoseStream(const Connection& connection, aura::v1::Retargeter::Stub& stub,
                            const aura::v1::SessionOpen& session,
                            const std::array<std::vector<Pose>, 2>& sources,
                            const StreamPlan& plan) {
  StreamOutcome out;
  if (sources[0].empty() || sources[0].size() != sources[1].size()) {
    out.status = absl::InvalidArgumentError("both actors need the same, non-zero number of poses");
    return out;
  }
  const auto opened = Clock::now();
  std::unique_ptr<grpc::ClientContext> ctx = connection.Context(plan.deadline);
  auto call = stub.Retarget(ctx.get());
  out.latency_us.reserve(static_cast<size_t>(std::max<int64_t>(plan.frames, 0)));
  out.solve_us.reserve(out.latency_us.capacity());

  int64_t sent = 0;
  std::thread writer([&] { sent = SendFrames(*call, *ctx, session, sources, plan); });
  aura::v1::RetargetResponse response;
  while (call->Read(&response)) {
    out.latency_us.push_back(static_cast<double>(NowUs() - response.capture_time_us()));
    out.solve_us.push_back(response.diagnostics().solve_time_us());
    out.frames_dropped = response.diagnostics().frames_dropped();
    out.guarded_vertices += response.diagnostics().guarded_vertices();
    if (plan.keep_poses) {
      StreamAnswer answer;
      answer.frame_number = response.frame_number();
      absl::StatusOr<Pose> a = PoseFromProto(response.target_a());
      absl::StatusOr<Pose> b = PoseFromProto(response.target_b());
      if (!a.ok() || !b.ok()) {
        ctx->TryCancel();
        out.status = a.ok() ? b.status() : a.status();
        break;
      }
      answer.targets = {*a, *b};
      out.answers.push_back(std::move(answer));
    }
  }
  writer.join();
  const grpc::Status finished = call->Finish();
  if (out.status.ok()) out.status = FromGrpc(finished, "Retarget");
  out.sent = sent;
  out.received = static_cast<int64_t>(out.latency_us.size());
  out.seconds = std::chrono::duration<double>(Clock::now() - opened).count();
  return out;
}

}  // namespace aura::client
