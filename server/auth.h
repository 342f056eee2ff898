// Optional bearer-token authentication: "authorization: Bearer <token>" metadata, the token
// read from a file at start (surrounding whitespace trimmed, so `echo token > file` works).
//
// The rule, on plain-text and TLS ports alike: the health service is open (load balancers
// and orchestrators probe it without credentials); every other call needs the token.
//   * the Retargeter handlers call Check() first and answer UNAUTHENTICATED and nothing
//     else (so a refused stream is counted and logged like any other refusal);
//   * every other service (reflection) is guarded by MakeInterceptorFactory(): a server
//     interceptor, because gRPC runs an AuthMetadataProcessor on secure ports only, and one
//     that would also strip the header the handlers read.
#pragma once

#include <map>
#include <memory>
#include <string>

#include <grpcpp/grpcpp.h>
#include <grpcpp/support/server_interceptor.h>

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
  // For ServerBuilder::experimental().SetInterceptorCreators: refuses calls to services other
  // than health and aura.v1.Retargeter without the token; null when disabled.
  std::unique_ptr<grpc::experimental::ServerInterceptorFactoryInterface> MakeInterceptorFactory()
      const;

  // Constant-time comparison of a presented header value with "Bearer <token>".
  bool Matches(std::string_view header_value) const;

 private:
  std::string token_;
};

}  // namespace aura::server
