#include "server/auth.h"

#include <fstream>
#include <sstream>

#include <grpc/grpc.h>

#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"

namespace aura::server {
namespace {

constexpr std::string_view kHeader = "authorization";
constexpr std::string_view kBearer = "Bearer ";
constexpr std::string_view kHealthPrefix = "/grpc.health.v1.Health/";
constexpr std::string_view kRetargeterPrefix = "/aura.v1.Retargeter/";

// Calls the handlers check themselves (they count and log refusals), or that need no token.
bool GuardedByHandlersOrOpen(std::string_view method) {
  return method.starts_with(kHealthPrefix) || method.starts_with(kRetargeterPrefix);
}

// Refuses the call as soon as its metadata arrives, before the handler sees a message:
// cancelling with a status sends that status to the client as the call's end.
class TokenInterceptor final : public grpc::experimental::Interceptor {
 public:
  TokenInterceptor(const BearerAuth& auth, grpc::experimental::ServerRpcInfo* info)
      : auth_(auth), info_(info) {}

  void Intercept(grpc::experimental::InterceptorBatchMethods* methods) override {
    using grpc::experimental::InterceptionHookPoints;
    if (methods->QueryInterceptionHookPoint(InterceptionHookPoints::POST_RECV_INITIAL_METADATA)) {
      if (grpc::Status s = auth_.Check(*methods->GetRecvInitialMetadata()); !s.ok()) {
        grpc_call_cancel_with_status(info_->server_context()->c_call(),
                                     static_cast<grpc_status_code>(s.error_code()),
                                     s.error_message().c_str(), nullptr);
      }
    }
    methods->Proceed();
  }

 private:
  const BearerAuth& auth_;
  grpc::experimental::ServerRpcInfo* const info_;
};

class TokenInterceptorFactory final : public grpc::experimental::ServerInterceptorFactoryInterface {
 public:
  explicit TokenInterceptorFactory(BearerAuth auth) : auth_(std::move(auth)) {}
  grpc::experimental::Interceptor* CreateServerInterceptor(
      grpc::experimental::ServerRpcInfo* info) override {
    if (GuardedByHandlersOrOpen(info->method())) return nullptr;
    return new TokenInterceptor(auth_, info);
  }

 private:
  const BearerAuth auth_;
};

}  // namespace

absl::StatusOr<BearerAuth> BearerAuth::FromTokenFile(const std::string& path) {
  if (path.empty()) return BearerAuth();
  std::ifstream in(path);
  if (!in) return absl::NotFoundError(absl::StrCat("cannot read auth token file ", path));
  std::stringstream ss;
  ss << in.rdbuf();
  std::string token(absl::StripAsciiWhitespace(ss.str()));
  if (token.empty()) {
    return absl::InvalidArgumentError(absl::StrCat("auth token file ", path, " is empty"));
  }
  if (token.find_first_of(" \t\r\n") != std::string::npos) {
    return absl::InvalidArgumentError(
        absl::StrCat("auth token file ", path, " holds more than one word"));
  }
  return BearerAuth(std::move(token));
}

bool BearerAuth::Matches(std::string_view value) const {
  if (!value.starts_with(kBearer)) return false;
  value.remove_prefix(kBearer.size());
  // Length leaks, content does not: accumulate differences over the whole token.
  if (value.size() != token_.size()) return false;
  unsigned char diff = 0;
  for (size_t i = 0; i < token_.size(); ++i) {
    diff |= static_cast<unsigned char>(value[i] ^ token_[i]);
  }
  return diff == 0;
}

grpc::Status BearerAuth::Check(
    const std::multimap<grpc::string_ref, grpc::string_ref>& metadata) const {
  if (!enabled()) return grpc::Status::OK;
  auto it = metadata.find(grpc::string_ref(kHeader.data(), kHeader.size()));
  if (it == metadata.end()) {
    return {grpc::StatusCode::UNAUTHENTICATED, "missing authorization: Bearer <token>"};
  }
  if (!Matches(std::string_view(it->second.data(), it->second.size()))) {
    return {grpc::StatusCode::UNAUTHENTICATED, "invalid bearer token"};
  }
  return grpc::Status::OK;
}

std::unique_ptr<grpc::experimental::ServerInterceptorFactoryInterface>
BearerAuth::MakeInterceptorFactory() const {
  if (!enabled()) return nullptr;
  return std::make_unique<TokenInterceptorFactory>(*this);
}

}  // namespace aura::server
