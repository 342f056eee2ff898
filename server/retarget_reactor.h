// One Retarget stream: a gRPC callback bidi reactor (one read and one write in flight).
//
// The method is registered raw (bytes in, bytes out) and the reactor parses each request
// itself: with typed messages gRPC reports a request that does not parse exactly like the
// client's half-close (a failed read), and the stream would end OK. Here it ends with
// INVALID_ARGUMENT naming the request, after the frames accepted before it are answered.
//
// Reactions only decode, validate and hand over; every engine call (Open, Process) runs on
// the WorkerPool. One read and one write are in flight at most, and at most one worker task
// per stream, so the engine object is never used concurrently. All decisions are taken
// under mu_ by NextActionsLocked(), and the gRPC calls they imply (StartRead, StartWrite,
// Finish) and task submission are made after unlocking, so a reaction on another thread can
// never deadlock against us.
//
// Ending: a terminal status (error, client half-close or unparseable request after the last
// answer, cancellation,
// idle timeout, shutdown) is recorded once in status_; Finish is called when no worker task
// and no write are outstanding, after the answers already computed are written. Cancellation
// also fires the engine's stop token and forgets waiting frames.
//
// Lifetime: reference-counted (LiveStream). gRPC's reference is released in OnDone; worker
// tasks and the StreamRegistry hold their own, so the object outlives whichever finishes last.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <optional>
#include <stop_token>

#include <grpcpp/grpcpp.h>

#include "aura/v1/retarget_service.grpc.pb.h"
#include "server/auth.h"
#include "server/character_registry.h"
#include "server/pending_frames.h"
#include "server/request_parser.h"
#include "server/retarget_engine.h"
#include "server/server_stats.h"
#include "server/stream_registry.h"
#include "server/worker_pool.h"

namespace aura::server {

// What every stream of one server shares; owned by the server, outlives every stream.
struct StreamEnv {
  std::shared_ptr<const CharacterRegistry> registry;
  EngineFactory engine_factory;
  WorkerPool* pool = nullptr;
  ServerStats* stats = nullptr;
  StreamRegistry* streams = nullptr;
  const BearerAuth* auth = nullptr;
};

class RetargetReactor final : public grpc::ServerBidiReactor<grpc::ByteBuffer, grpc::ByteBuffer>,
                              public LiveStream {
 public:
  RetargetReactor(const StreamEnv& env, grpc::CallbackServerContext* context);

  void OnReadDone(bool ok) override;
  void OnWriteDone(bool ok) override;
  void OnCancel() override;
  void OnDone() override;

  void Ref() override { refs_.fetch_add(1, std::memory_order_relaxed); }
  void Unref() override;
  void CheckIdle(std::chrono::steady_clock::time_point now,
                 std::chrono::milliseconds timeout) override;
  void BeginShutdown() override;

 private:
  using Clock = std::chrono::steady_clock;
  // Answers computed but not yet written; a worker only starts a frame when a slot is free,
  // so a client that stops reading cannot make the server buffer without bound.
  static constexpr int kOutboxSlots = 4;

  struct Actions {
    bool read = false;
    const grpc::ByteBuffer* write = nullptr;
    bool submit = false;
    std::optional<grpc::Status> finish;
  };

  ~RetargetReactor() override = default;
  Actions NextActionsLocked();
  void Run(const Actions& actions);
  void HandleRequestLocked(const aura::v1::RetargetRequest& request);
  // Records the terminal status (first one wins); stop_work also cancels the engine and
  // forgets waiting frames.
  void EndLocked(grpc::Status status, bool stop_work);
  // Refuses the stream before its first read: counted, logged, finished.
  void Reject(grpc::Status status);
  void LogEndLocked(const grpc::Status& status) const;
  void WorkerStep();  // on the pool: open the engine or solve one frame

  const StreamEnv& env_;
  grpc::CallbackServerContext* const context_;
  std::atomic<int> refs_{1};  // gRPC's, released in OnDone
  bool registered_ = false;   // in env_.streams (counts against the limit)
  std::string peer_;

  std::mutex mu_;
  grpc::ByteBuffer request_bytes_;  // target of the one read in flight
  RequestParser parser_;  // parses request_bytes_; the message lives until the next read
  uint64_t requests_ = 0;
  bool reading_ = false;
  bool read_done_ = false;  // no more requests: half-close, unparseable request, call ended
  // How the stream ends once read_done_ and every accepted frame is answered.
  grpc::Status end_of_requests_ = grpc::Status::OK;
  Clock::time_point waiting_since_;  // when the read in flight was issued

  bool session_received_ = false;
  bool open_started_ = false;
  bool engine_open_ = false;
  SessionConfig config_;  // written once before session_received_, read-only afterwards
  StreamPolicy policy_;
  PendingFrames pending_;
  SourceFrame decoded_;  // scratch for the frame being validated
  uint64_t frames_answered_ = 0;

  bool working_ = false;  // a WorkerStep is queued or running
  std::unique_ptr<RetargetSessionEngine> engine_;  // used only by the (single) worker task
  SourceFrame current_;                            // likewise
  FrameResult result_;                             // likewise
  std::stop_source stop_;

  aura::v1::RetargetResponse response_;  // scratch of the worker, serialized into outbox_
  std::array<grpc::ByteBuffer, kOutboxSlots> outbox_;  // serialized answers, a ring
  int out_head_ = 0;
  int out_count_ = 0;
  bool writing_ = false;

  std::optional<grpc::Status> status_;
  bool finished_ = false;
};

}  // namespace aura::server
