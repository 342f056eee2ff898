// How every Aura client reaches the server: one channel per process (reused by every stub and
// stream, as gRPC recommends) and a per-call context that carries the deadline and, when the
// server has authentication on, the bearer token.
#pragma once

#include <chrono>
#include <memory>
#include <string>

#include <grpcpp/grpcpp.h>

#include "absl/status/statusor.h"

namespace aura::client {

struct ChannelConfig {
  std::string target;      // HOST:PORT
  std::string tls_ca_file;  // PEM roots; empty: plain text
  std::string token_file;   // bearer token file; empty: no authentication
};

class Connection {
 public:
  // Reads the CA and token files (surrounding whitespace of the token trimmed, like the
  // server) and creates the channel. The channel connects lazily; WaitReady() forces it.
  static absl::StatusOr<Connection> Open(const ChannelConfig& config);

  const std::shared_ptr<grpc::Channel>& channel() const { return channel_; }
  // A fresh context (contexts are single-use) with `deadline` from now and the token header.
  std::unique_ptr<grpc::ClientContext> Context(std::chrono::milliseconds deadline) const;
  // Blocks until the channel is connected or `timeout` passes; false on timeout.
  bool WaitReady(std::chrono::milliseconds timeout) const;

 private:
  std::shared_ptr<grpc::Channel> channel_;
  std::string authorization_;  // "Bearer <token>" or empty
};

// grpc::Status -> absl::Status with the same code and message, prefixed by `what`.
absl::Status FromGrpc(const grpc::Status& status, const std::string& what);

}  // namespace aura::client
