#include "server/auth.h"

#include <fstream>
#include <sstream>

#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"

namespace aura::server {
namespace {

constexpr std::string_view kHeader = "authorization";
constexpr std::string_view kBearer = "Bearer ";
constexpr std::string_view kHealthPrefix = "/grpc.health.v1.Health/";

class TokenProcessor final : public grpc::AuthMetadataProcessor {
 public:
  explicit TokenProcessor(BearerAuth auth) : auth_(std::move(auth)) {}
  // A string comparison: no reason to hop to gRPC's blocking-processor thread.
  bool IsBlocking() const override { return false; }

  grpc::Status Process(const InputMetadata& metadata, grpc::AuthContext*,
                       OutputMetadata* consumed, OutputMetadata*) override {
    auto path = metadata.find(":path");
    if (path != metadata.end() &&
        std::string_view(path->second.data(), path->second.size()).starts_with(kHealthPrefix)) {
      return grpc::Status::OK;
    }
    auto it = metadata.find(grpc::string_ref(kHeader.data(), kHeader.size()));
    if (it == metadata.end()) {
      return {grpc::StatusCode::UNAUTHENTICATED, "missing authorization: Bearer <token>"};
    }
    if (!auth_.Matches(std::string_view(it->second.data(), it->second.size()))) {
      return {grpc::StatusCode::UNAUTHENTICATED, "invalid bearer token"};
    }
    consumed->insert({std::string(kHeader), std::string(it->second.data(), it->second.size())});
    return grpc::Status::OK;
  }

 private:
  BearerAuth auth_;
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

std::shared_ptr<grpc::AuthMetadataProcessor> BearerAuth::MakeProcessor() const {
  if (!enabled()) return nullptr;
  return std::make_shared<TokenProcessor>(*this);
}

}  // namespace aura::server
