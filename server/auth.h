// Optional bearer-token authentication: "authorization: Bearer <token>" metadata, the token
// read from a file at start (surrounding whitespace trimmed, so `echo token > file` works).
//
// Two enforcement points, because gRPC only runs an AuthMetadataProcessor on secure
// credentials:
//   * with TLS, MakeProcessor() rejects every call without the token before any handler runs
//     (all services, including reflection), except the health service, which load balancers
//     and orchestrators probe without credentials;
//   * always, the Retargeter handlers call Check() first and answer UNAUTHENTICATED and
//     nothing else, which is what protects them on a plain-text port.
#pragma once

#include <map>
#include <memory>
#include <string>

#include <grpcpp/grpcpp.h>
#include <grpcpp/security/auth_metadata_processor.h>

#include "absl/status/statusor.h"

namespace aura::server {

class BearerAuth {
 public:
  BearerAuth() = default;  // disabled: every call is allowed
  explicit BearerAuth(std::string token) : token_(std::move(token)) {}

  // Empty path: disabled. An unreadable or empty token file is an error (a server started
  // with --auth-token-file must never run unauthenticated by accident).
  static absl::StatusOr<BearerAuth> FromTokenFile(const std::string& path);

  bool enabled() const { return !token_.empty(); }
  // OK, or UNAUTHENTICATED saying what is missing (never echoing the presented token).
  grpc::Status Check(const std::multimap<grpc::string_ref, grpc::string_ref>& metadata) const;
  // For SslServerCredentials::SetAuthMetadataProcessor; null when disabled.
  std::shared_ptr<grpc::AuthMetadataProcessor> MakeProcessor() const;

  // Constant-time comparison of a presented header value with "Bearer <token>".
  bool Matches(std::string_view header_value) const;

 private:
  std::string token_;
};

}  // namespace aura::server
