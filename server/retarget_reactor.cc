#include "server/retarget_reactor.h"

#include <spdlog/spdlog.h>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "server/frame_validation.h"
#include "server/proto_convert.h"
#include "server/session_validation.h"

namespace aura::server {
namespace {

grpc::Status ToGrpc(const absl::Status& s) {
  return {static_cast<grpc::StatusCode>(s.code()), std::string(s.message())};
}

}  // namespace

RetargetReactor::RetargetReactor(const StreamEnv& env, grpc::CallbackServerContext* context)
    : env_(env), context_(context), peer_(context->peer()) {
  // Refusals finish before the first read: the client learns nothing but the status.
  if (grpc::Status auth = env_.auth->Check(context_->client_metadata()); !auth.ok()) {
    Reject(auth);
    return;
  }
  switch (env_.streams->Add(this)) {
    case StreamRegistry::AddResult::kFull:
      Reject({grpc::StatusCode::RESOURCE_EXHAUSTED,
              absl::StrCat("the server's limit of ", env_.streams->max_streams(),
                           " concurrent streams is reached; retry later")});
      return;
    case StreamRegistry::AddResult::kShuttingDown:
      Reject({grpc::StatusCode::UNAVAILABLE, "the server is shutting down"});
      return;
    case StreamRegistry::AddResult::kAdded:
      break;
  }
  registered_ = true;
  env_.stats->StreamOpened();
  Actions actions;
  {
    std::lock_guard lock(mu_);
    actions = NextActionsLocked();
  }
  Run(actions);
}

void RetargetReactor::Reject(grpc::Status status) {
  env_.stats->StreamRejected();
  spdlog::warn("stream from {} rejected: {}: {}", peer_,
               absl::StatusCodeToString(static_cast<absl::StatusCode>(status.error_code())),
               status.error_message());
  finished_ = true;
  Finish(std::move(status));
}

void RetargetReactor::Unref() {
  if (refs_.fetch_sub(1, std::memory_order_acq_rel) == 1) delete this;
}

void RetargetReactor::OnDone() {
  if (registered_) {
    env_.streams->Remove(this);  // after this no new registry ref can be taken
    env_.stats->StreamClosed();
  }
  Unref();
}

RetargetReactor::Actions RetargetReactor::NextActionsLocked() {
  Actions a;
  if (finished_) return a;
  // QUEUE backpressure: while the queue is full, leave the client's frames in flow control.
  const bool room = !session_received_ || pending_.latest_only() || !pending_.full();
  if (!status_ && !reading_ && !read_done_ && room) {
    reading_ = true;
    waiting_since_ = Clock::now();
    a.read = true;
  }
  if (!status_ && !working_ && session_received_) {
    const bool open_now = !open_started_;
    const bool solve_now = engine_open_ && !pending_.empty() && out_count_ < kOutboxSlots;
    if (open_now || solve_now) {
      open_started_ = true;
      working_ = true;
      a.submit = true;
    }
  }
  if (!writing_ && out_count_ > 0) {
    writing_ = true;
    a.write = &outbox_[out_head_];
  }
  // No more requests and every accepted frame is answered: OK after the client's half-close.
  if (!status_ && read_done_ && !working_ && pending_.empty() && out_count_ == 0) {
    status_ = end_of_requests_;
  }
  if (status_ && !working_ && !writing_ && out_count_ == 0) {
    finished_ = true;
    a.finish = *status_;
    a.read = false;
    LogEndLocked(*status_);
  }
  return a;
}

void RetargetReactor::Run(const Actions& a) {
  if (a.read) StartRead(&request_bytes_);
  if (a.write != nullptr) StartWrite(a.write);
  if (a.submit) {
    Ref();  // the task's own reference
    env_.pool->Submit([this] { WorkerStep(); });
  }
  if (a.finish) {
    Finish(*a.finish);  // last: OnDone may follow at once on another thread
  }
}

void RetargetReactor::LogEndLocked(const grpc::Status& s) const {
  if (s.ok() || s.error_code() == grpc::StatusCode::CANCELLED) {
    spdlog::info("stream {} ({}): {} frames answered, {} dropped, {}", peer_, config_.label,
                 frames_answered_, pending_.dropped(), s.ok() ? "OK" : s.error_message());
  } else {
    spdlog::warn("stream {} ({}): ended with code {}: {}", peer_, config_.label,
                 static_cast<int>(s.error_code()), s.error_message());
  }
}

void RetargetReactor::EndLocked(grpc::Status status, bool stop_work) {
  if (!status_) status_ = std::move(status);
  if (stop_work) {
    stop_.request_stop();
    env_.stats->FramesDropped(static_cast<uint64_t>(pending_.Clear()));
  }
}

void RetargetReactor::HandleRequestLocked(const v1::RetargetRequest& request) {
  const uint64_t index = requests_++;
  if (absl::Status s = CheckRequestOrder(session_received_, index, request); !s.ok()) {
    EndLocked(ToGrpc(s), /*stop_work=*/true);
    return;
  }
  if (request.has_session()) {
    if (absl::Status s = DecodeSession(request.session(), *env_.registry, &config_, &policy_);
        !s.ok()) {
      EndLocked(ToGrpc(s), true);
      return;
    }
    pending_ = PendingFrames(policy_);
    session_received_ = true;
    spdlog::info("stream {} ({}): session {} + {}, {}", peer_, config_.label,
                 config_.targets[0]->body.name, config_.targets[1]->body.name,
                 pending_.latest_only() ? "LATEST_ONLY"
                                        : absl::StrCat("QUEUE of ", policy_.queue_capacity));
    return;
  }
  if (absl::Status s = DecodeFrame(request.frame(), &config_, &decoded_); !s.ok()) {
    EndLocked(ToGrpc(s), true);
    return;
  }
  env_.stats->FrameReceived();
  if (pending_.Push(decoded_) == PendingFrames::PushResult::kReplacedOldest) {
    env_.stats->FramesDropped(1);
  }
}

void RetargetReactor::OnReadDone(bool ok) {
  Actions actions;
  {
    std::lock_guard lock(mu_);
    reading_ = false;
    if (!ok) {
      read_done_ = true;
      // A failed read is a half-close or a broken call; only the latter must not end "OK".
      if (context_->IsCancelled()) {
        EndLocked({grpc::StatusCode::CANCELLED, "cancelled (client cancel or deadline)"}, true);
      }
    } else if (!status_) {
      if (const v1::RetargetRequest* request = parser_.Parse(&request_bytes_)) {
        HandleRequestLocked(*request);
      } else {
        // Like a half-close, but the stream then ends with this error.
        read_done_ = true;
        end_of_requests_ = {
            grpc::StatusCode::INVALID_ARGUMENT,
            absl::StrCat("request ", requests_++, ": not a parseable aura.v1.RetargetRequest")};
      }
    }
    actions = NextActionsLocked();
  }
  Run(actions);
}

void RetargetReactor::OnWriteDone(bool ok) {
  Actions actions;
  {
    std::lock_guard lock(mu_);
    writing_ = false;
    out_head_ = (out_head_ + 1) % kOutboxSlots;
    --out_count_;
    if (!ok) {
      // The call is broken (client gone): nothing more can be delivered.
      out_count_ = 0;
      EndLocked({grpc::StatusCode::CANCELLED, "the client went away"}, true);
    }
    actions = NextActionsLocked();
  }
  Run(actions);
}

void RetargetReactor::OnCancel() {
  Actions actions;
  {
    std::lock_guard lock(mu_);
    EndLocked({grpc::StatusCode::CANCELLED, "cancelled (client cancel or deadline)"}, true);
    actions = NextActionsLocked();
  }
  Run(actions);
}

void RetargetReactor::CheckIdle(Clock::time_point now, std::chrono::milliseconds timeout) {
  Actions actions;
  {
    std::lock_guard lock(mu_);
    // Idle means: we are waiting for the client, not the client for us.
    if (status_ || !reading_ || now - waiting_since_ < timeout) return;
    EndLocked({grpc::StatusCode::DEADLINE_EXCEEDED,
               absl::StrCat("stream idle: no request for ", timeout.count() / 1000.0,
                            " s (server --idle-timeout-s)")},
              true);
    actions = NextActionsLocked();
  }
  Run(actions);
}

void RetargetReactor::BeginShutdown() {
  Actions actions;
  {
    std::lock_guard lock(mu_);
    // Keep the frame being solved (its answer is still written); forget the waiting ones.
    env_.stats->FramesDropped(static_cast<uint64_t>(pending_.Clear()));
    EndLocked({grpc::StatusCode::UNAVAILABLE, "the server is shutting down"}, false);
    actions = NextActionsLocked();
  }
  Run(actions);
}

void RetargetReactor::WorkerStep() {
  bool open = false, have_frame = false;
  {
    std::lock_guard lock(mu_);
    if (!status_) {
      open = !engine_open_;
      if (!open) have_frame = pending_.Pop(&current_);
    }
  }
  std::optional<grpc::Status> failure;
  FrameOutcome outcome = FrameOutcome::kCancelled;
  double solve_us = 0;
  if (stop_.stop_requested()) {
    // Cancelled before we started: do nothing.
  } else if (open) {
    absl::StatusOr<std::unique_ptr<RetargetSessionEngine>> engine = env_.engine_factory();
    absl::Status s = engine.ok() ? (*engine)->Open(config_) : engine.status();
    if (s.ok()) {
      engine_ = *std::move(engine);
    } else {
      failure = ToGrpc(s);
    }
  } else if (have_frame) {
    const auto start = Clock::now();
    outcome = engine_->Process(current_, stop_.get_token(), &result_);
    solve_us = std::chrono::duration<double, std::micro>(Clock::now() - start).count();
    if (outcome == FrameOutcome::kFailed) {
      failure = grpc::Status(grpc::StatusCode::INTERNAL,
                             absl::StrCat("frame ", current_.frame_number,
                                          ": the retargeting engine failed on this frame"));
    }
  }

  Actions actions;
  {
    std::lock_guard lock(mu_);
    working_ = false;
    if (open && engine_ != nullptr) engine_open_ = true;
    if (failure) EndLocked(*failure, true);
    if (outcome == FrameOutcome::kOk && out_count_ < kOutboxSlots) {
      v1::RetargetResponse& r = response_;
      r.set_frame_number(current_.frame_number);
      r.set_capture_time_us(current_.capture_time_us);
      PoseToProto(result_.targets[0], r.mutable_target_a());
      PoseToProto(result_.targets[1], r.mutable_target_b());
      v1::FrameDiagnostics* d = r.mutable_diagnostics();
      d->set_interaction_points(static_cast<uint32_t>(result_.diagnostics.interaction_points));
      d->set_energy(result_.diagnostics.energy);
      d->set_iterations(static_cast<uint32_t>(result_.diagnostics.iterations));
      d->set_guarded_vertices(static_cast<uint32_t>(result_.diagnostics.guarded_vertices));
      d->set_solve_time_us(static_cast<uint32_t>(solve_us));
      d->set_frames_dropped(pending_.dropped());
      // A few kilobytes, bounded by the joint count. The slot still holds the bytes of its
      // last write, which the writer requires gone.
      grpc::ByteBuffer& slot = outbox_[(out_head_ + out_count_) % kOutboxSlots];
      slot.Clear();
      bool own_buffer = false;
      grpc::SerializationTraits<v1::RetargetResponse>::Serialize(r, &slot, &own_buffer);
      ++out_count_;
      ++frames_answered_;
      env_.stats->FrameProcessed(solve_us);
    }
    actions = NextActionsLocked();
  }
  Run(actions);
  Unref();  // the task's reference; may delete this
}

}  // namespace aura::server
