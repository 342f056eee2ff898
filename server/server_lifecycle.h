// The server's lifecycle: an AuraServer hosts the Retargeter service (retargeter_service.h)
// plus the standard health and reflection services, listening on one address, with its
// worker pool and housekeeping (idle timeouts, the periodic stats log line), from Start to a
// graceful Shutdown. main.cc wraps it in flags and signals; tests run it in-process on
// 127.0.0.1:0.
#pragma once

#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include <grpcpp/grpcpp.h>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "server/auth.h"
#include "server/character_registry.h"
#include "server/retarget_engine.h"
#include "server/retargeter_service.h"
#include "server/server_stats.h"
#include "server/stream_registry.h"
#include "server/worker_pool.h"

namespace aura::server {

struct ServerOptions {
  std::string listen = "127.0.0.1:50051";  // HOST:PORT; port 0 picks a free one (port())
  int threads = 0;                         // solver threads; 0: one per hardware thread
  int max_streams = 32;                    // concurrent Retarget streams; more: RESOURCE_EXHAUSTED
  int max_message_bytes = 4 << 20;         // largest request accepted, bytes
  double idle_timeout_s = 60;    // a stream waiting this long for its client ends; 0: never
  double shutdown_grace_s = 5;   // open streams get this long to end after Shutdown()
  double stats_interval_s = 10;  // period of the stats log line; 0: no line
  std::string tls_cert_file;     // PEM; with tls_key_file enables TLS
  std::string tls_key_file;
  std::string auth_token_file;  // enables bearer-token auth (auth.h)

  // OK if usable, else INVALID_ARGUMENT naming the field (and its flag) to fix.
  absl::Status Validate() const;
};

class AuraServer {
 public:
  // Builds and starts the server; errors name the option at fault (bad address, unreadable
  // certificate or token file, port in use).
  static absl::StatusOr<std::unique_ptr<AuraServer>> Start(
      const ServerOptions& options, std::shared_ptr<const CharacterRegistry> registry,
      EngineFactory engine_factory);
  ~AuraServer();  // Shutdown()

  int port() const { return port_; }
  const ServerStats& stats() const { return stats_; }
  int open_streams() const { return streams_.size(); }

  // Graceful and bounded: health NOT_SERVING, refuse new streams, let every open stream
  // answer its current frame and end with UNAVAILABLE, cancel whatever is still open after
  // shutdown_grace_s, then wait for the workers. Idempotent, thread-safe; blocks.
  void Shutdown();

 private:
  AuraServer(const ServerOptions& options, std::shared_ptr<const CharacterRegistry> registry,
             EngineFactory engine_factory, BearerAuth auth);
  void Housekeep();  // the housekeeper thread's loop

  const ServerOptions options_;
  BearerAuth auth_;
  ServerStats stats_;
  StreamRegistry streams_;
  WorkerPool pool_;
  RetargeterService service_;
  std::unique_ptr<grpc::Server> server_;
  int port_ = 0;

  std::mutex mu_;
  std::condition_variable wake_;
  bool stopping_ = false;
  bool shut_down_ = false;
  std::thread housekeeper_;
};

}  // namespace aura::server
