#include "server/server_lifecycle.h"

#include <fstream>
#include <sstream>

#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/health_check_service_interface.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/x509.h>
#include <spdlog/spdlog.h>

#include "absl/strings/str_cat.h"

namespace aura::server {
namespace {

absl::StatusOr<std::string> ReadFile(const std::string& path, absl::string_view what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrCat("cannot read ", what, " ", path));
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// gRPC only finds out when the port is opened, and says no more than that it failed.
absl::Status CheckKeyPair(const std::string& cert_pem, const std::string& key_pem,
                          const ServerOptions& options) {
  std::unique_ptr<BIO, decltype(&BIO_free)> cert_bio(
      BIO_new_mem_buf(cert_pem.data(), static_cast<int>(cert_pem.size())), BIO_free);
  std::unique_ptr<X509, decltype(&X509_free)> cert(
      PEM_read_bio_X509(cert_bio.get(), nullptr, nullptr, nullptr), X509_free);
  if (cert == nullptr) {
    return absl::InvalidArgumentError(absl::StrCat(
        "TLS certificate (--tls-cert) ", options.tls_cert_file, " holds no PEM certificate"));
  }
  std::unique_ptr<BIO, decltype(&BIO_free)> key_bio(
      BIO_new_mem_buf(key_pem.data(), static_cast<int>(key_pem.size())), BIO_free);
  std::unique_ptr<EVP_PKEY, decltype(&EVP_PKEY_free)> key(
      PEM_read_bio_PrivateKey(key_bio.get(), nullptr, nullptr, nullptr), EVP_PKEY_free);
  if (key == nullptr) {
    return absl::InvalidArgumentError(absl::StrCat("TLS key (--tls-key) ", options.tls_key_file,
                                                   " holds no unencrypted PEM private key"));
  }
  const bool match = X509_check_private_key(cert.get(), key.get()) == 1;
  ERR_clear_error();  // leave no failure behind for gRPC's own use of OpenSSL
  if (!match) {
    return absl::InvalidArgumentError(
        absl::StrCat("TLS certificate and key do not match (--tls-cert ", options.tls_cert_file,
                     ", --tls-key ", options.tls_key_file, ")"));
  }
  return absl::OkStatus();
}

absl::StatusOr<std::shared_ptr<grpc::ServerCredentials>> MakeCredentials(
    const ServerOptions& options) {
  if (options.tls_cert_file.empty()) return grpc::InsecureServerCredentials();
  absl::StatusOr<std::string> cert = ReadFile(options.tls_cert_file, "--tls-cert");
  if (!cert.ok()) return cert.status();
  absl::StatusOr<std::string> key = ReadFile(options.tls_key_file, "--tls-key");
  if (!key.ok()) return key.status();
  if (absl::Status s = CheckKeyPair(*cert, *key, options); !s.ok()) return s;
  grpc::SslServerCredentialsOptions ssl;
  ssl.pem_key_cert_pairs.push_back({*key, *cert});
  return grpc::SslServerCredentials(ssl);
}

}  // namespace

absl::Status ServerOptions::Validate() const {
  // Messages name the field and its aura-server flag.
  const auto invalid = [](auto&&... parts) {
    return absl::InvalidArgumentError(absl::StrCat(parts...));
  };
  if (listen.empty() || listen.find(':') == std::string::npos) {
    return invalid("listen (--listen): \"", listen, "\" is not HOST:PORT");
  }
  if (threads < 0 || threads > 256) {
    return invalid("threads (--threads): ", threads, " is not in [0, 256]");
  }
  if (max_streams < 1) return invalid("max_streams (--max-streams): ", max_streams, " is not >= 1");
  if (max_message_bytes < 4096) {
    return invalid("max_message_bytes (--max-message-bytes): ", max_message_bytes,
                   " is not >= 4096");
  }
  if (!(idle_timeout_s >= 0)) {
    return invalid("idle_timeout_s (--idle-timeout-s): ", idle_timeout_s, " is not >= 0");
  }
  if (!(shutdown_grace_s >= 0)) {
    return invalid("shutdown_grace_s: ", shutdown_grace_s, " is not >= 0");
  }
  if (!(stats_interval_s >= 0)) {
    return invalid("stats_interval_s (--stats-interval-s): ", stats_interval_s, " is not >= 0");
  }
  if (tls_cert_file.empty() != tls_key_file.empty()) {
    return invalid("tls_cert_file and tls_key_file (--tls-cert, --tls-key) go together");
  }
  return absl::OkStatus();
}

AuraServer::AuraServer(const ServerOptions& options,
                       std::shared_ptr<const CharacterRegistry> registry,
                       EngineFactory engine_factory, BearerAuth auth)
    : options_(options),
      auth_(std::move(auth)),
      streams_(options.max_streams),
      pool_(options.threads),
      service_(StreamEnv{std::move(registry), std::move(engine_factory), &pool_, &stats_, &streams_,
                         &auth_}) {}

absl::StatusOr<std::unique_ptr<AuraServer>> AuraServer::Start(
    const ServerOptions& options, std::shared_ptr<const CharacterRegistry> registry,
    EngineFactory engine_factory) {
  if (absl::Status s = options.Validate(); !s.ok()) return s;
  absl::StatusOr<BearerAuth> auth = BearerAuth::FromTokenFile(options.auth_token_file);
  if (!auth.ok()) return auth.status();
  absl::StatusOr<std::shared_ptr<grpc::ServerCredentials>> creds = MakeCredentials(options);
  if (!creds.ok()) return creds.status();

  std::unique_ptr<AuraServer> s(
      new AuraServer(options, std::move(registry), std::move(engine_factory), *auth));
  grpc::EnableDefaultHealthCheckService(true);
  grpc::reflection::InitProtoReflectionServerBuilderPlugin();
  grpc::ServerBuilder builder;
  builder.AddListeningPort(options.listen, *creds, &s->port_);
  builder.SetMaxReceiveMessageSize(options.max_message_bytes);
  builder.RegisterService(&s->service_);
  if (auto guard = s->auth_.MakeInterceptorFactory()) {
    std::vector<std::unique_ptr<grpc::experimental::ServerInterceptorFactoryInterface>> guards;
    guards.push_back(std::move(guard));
    builder.experimental().SetInterceptorCreators(std::move(guards));
  }
  s->server_ = builder.BuildAndStart();
  if (s->server_ == nullptr || s->port_ == 0) {
    return absl::UnavailableError(
        absl::StrCat("cannot listen on ", options.listen, " (address in use or not resolvable?)"));
  }
  s->server_->GetHealthCheckService()->SetServingStatus(true);
  s->housekeeper_ = std::thread([p = s.get()] { p->Housekeep(); });
  spdlog::info("aura-server: listening on port {} ({}, {}), {} solver threads, max {} streams",
               s->port_, options.tls_cert_file.empty() ? "plain text" : "TLS",
               s->auth_.enabled() ? "bearer-token auth" : "no auth", s->pool_.threads(),
               options.max_streams);
  return s;
}

AuraServer::~AuraServer() { Shutdown(); }

void AuraServer::Housekeep() {
  using Clock = std::chrono::steady_clock;
  const auto idle = std::chrono::milliseconds(static_cast<int64_t>(options_.idle_timeout_s * 1e3));
  const auto period = std::chrono::duration<double>(options_.stats_interval_s);
  Clock::time_point next_stats = Clock::now() + std::chrono::duration_cast<Clock::duration>(period);
  std::unique_lock lock(mu_);
  while (!stopping_) {
    // A coarse tick: idle timeouts are seconds, so 100 ms of slack is irrelevant.
    wake_.wait_for(lock, std::chrono::milliseconds(100));
    if (stopping_) break;
    lock.unlock();
    const Clock::time_point now = Clock::now();
    if (idle.count() > 0) {
      streams_.ForEach([&](LiveStream& s) { s.CheckIdle(now, idle); });
    }
    if (options_.stats_interval_s > 0 && now >= next_stats) {
      next_stats = now + std::chrono::duration_cast<Clock::duration>(period);
      const StatsSnapshot st = stats_.Snapshot();
      spdlog::info(
          "stats: {} streams open ({} total, {} rejected), {:.1f} frames/s, solve p50 "
          "{:.0f} us p99 {:.0f} us, {} frames processed, {} dropped",
          st.active_streams, st.streams_total, st.streams_rejected, st.frames_per_second,
          st.solve_p50_us, st.solve_p99_us, st.frames_processed, st.frames_dropped);
    }
    lock.lock();
  }
}

void AuraServer::Shutdown() {
  {
    std::lock_guard lock(mu_);
    if (shut_down_) return;
    shut_down_ = true;
  }
  const auto start = std::chrono::steady_clock::now();
  spdlog::info("aura-server: shutting down ({} streams open, grace {} s)", streams_.size(),
               options_.shutdown_grace_s);
  if (server_ != nullptr) server_->GetHealthCheckService()->SetServingStatus(false);
  streams_.BeginShutdown();
  // The grace is for open streams only. gRPC's own graceful shutdown would also wait, to the
  // deadline, for every client connection to close, idle ones included; so wait for the
  // streams here and then end whatever is left at once.
  streams_.WaitUntilEmpty(start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                      std::chrono::duration<double>(options_.shutdown_grace_s)));
  if (server_ != nullptr) server_->Shutdown(std::chrono::system_clock::now());
  {
    std::lock_guard lock(mu_);
    stopping_ = true;
  }
  wake_.notify_all();
  if (housekeeper_.joinable()) housekeeper_.join();
  pool_.Wait();
  if (server_ != nullptr) server_->Wait();
  spdlog::info("aura-server: stopped in {:.2f} s",
               std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

}  // namespace aura::server
