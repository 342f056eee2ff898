#include "clients/cpp/client_channel.h"

#include <fstream>
#include <sstream>

#include "absl/strings/str_cat.h"
#include "absl/strings/strip.h"
#include "absl/strings/ascii.h"

namespace aura::client {
namespace {

absl::StatusOr<std::string> ReadWholeFile(const std::string& path, const char* what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrCat("cannot read ", what, " file ", path));
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

absl::StatusOr<Connection> Connection::Open(const ChannelConfig& config) {
  if (config.target.empty()) return absl::InvalidArgumentError("--target HOST:PORT is required");
  Connection c;
  std::shared_ptr<grpc::ChannelCredentials> creds = grpc::InsecureChannelCredentials();
  if (!config.tls_ca_file.empty()) {
    absl::StatusOr<std::string> ca = ReadWholeFile(config.tls_ca_file, "TLS CA");
    if (!ca.ok()) return ca.status();
    grpc::SslCredentialsOptions ssl;
    ssl.pem_root_certs = *ca;
    creds = grpc::SslCredentials(ssl);
  }
  if (!config.token_file.empty()) {
    absl::StatusOr<std::string> token = ReadWholeFile(config.token_file, "token");
    if (!token.ok()) return token.status();
    const std::string trimmed(absl::StripAsciiWhitespace(*token));
    if (trimmed.empty()) return absl::InvalidArgumentError("token file " + config.token_file + " is empty");
    c.authorization_ = absl::StrCat("Bearer ", trimmed);
  }
  grpc::ChannelArguments args;
  // Poses are ~2 KB; characters with their skin several MB: allow what GetCharacter sends.
  args.SetMaxReceiveMessageSize(64 << 20);
  c.channel_ = grpc::CreateCustomChannel(config.target, creds, args);
  return c;
}

std::unique_ptr<grpc::ClientContext> Connection::Context(std::chrono::milliseconds deadline) const {
  auto ctx = std::make_unique<grpc::ClientContext>();
  ctx->set_deadline(std::chrono::system_clock::now() + deadline);
  // Metadata rather than CallCredentials: gRPC refuses call credentials on plain-text
  // channels, and the server accepts the header on both (server/auth.h).
  if (!authorization_.empty()) ctx->AddMetadata("authorization", authorization_);
  return ctx;
}

bool Connection::WaitReady(std::chrono::milliseconds timeout) const {
  return channel_->WaitForConnected(std::chrono::system_clock::now() + timeout);
}

absl::Status FromGrpc(const grpc::Status& status, const std::string& what) {
  if (status.ok()) return absl::OkStatus();
  return absl::Status(static_cast<absl::StatusCode>(status.error_code()),
                      absl::StrCat(what, ": ", status.error_message()));
}

}  // namespace aura::client
