// aura-server: serves retargeting over gRPC. Every flag has an environment variable (the
// flag wins when both are given), so a container can be configured without a command line.
//
//   aura-server --listen 0.0.0.0:50051 --assets /var/lib/aura/assets
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "server/aura_retarget_engine.h"
#include "server/character_registry.h"
#include "server/retarget_engine.h"
#include "server/server_lifecycle.h"

int main(int argc, char** argv) {
  aura::server::ServerOptions options;
  std::string assets = "assets";
  bool build_cast = true;
  std::string log_level = "info";

  CLI::App app{
      "aura-server: streams two-person motion retargeted onto other characters (gRPC "
      "aura.v1.Retargeter, plus grpc.health.v1 and server reflection). SIGINT/SIGTERM shut "
      "down gracefully."};
  app.option_defaults()->always_capture_default();
  app.add_option("--listen", options.listen, "HOST:PORT to listen on")->envname("AURA_LISTEN");
  app.add_option("--assets", assets,
                 "directory of *.aura character assets, all loaded at start; if it is empty "
                 "or missing the built-in cast is built into it first (minutes)")
      ->envname("AURA_ASSETS");
  app.add_flag("!--no-build-cast", build_cast,
               "fail instead of building the built-in cast into an empty --assets directory")
      ->envname("AURA_NO_BUILD_CAST");
  app.add_option("--threads", options.threads, "solver threads (0: one per hardware thread)")
      ->envname("AURA_THREADS");
  app.add_option("--max-streams", options.max_streams,
                 "concurrent Retarget streams; beyond it new ones get RESOURCE_EXHAUSTED")
      ->envname("AURA_MAX_STREAMS");
  app.add_option("--max-message-bytes", options.max_message_bytes,
                 "largest request message accepted, bytes")
      ->envname("AURA_MAX_MESSAGE_BYTES");
  app.add_option("--idle-timeout-s", options.idle_timeout_s,
                 "end a stream (DEADLINE_EXCEEDED) whose client sends nothing for this long; "
                 "0: never")
      ->envname("AURA_IDLE_TIMEOUT_S");
  app.add_option("--shutdown-grace-s", options.shutdown_grace_s,
                 "on SIGTERM/SIGINT, open streams get this long to answer their current frame "
                 "before they are cancelled")
      ->envname("AURA_SHUTDOWN_GRACE_S");
  app.add_option("--stats-interval-s", options.stats_interval_s,
                 "period of the stats log line (streams, frames/s, solve p50/p99, drops); 0: off")
      ->envname("AURA_STATS_INTERVAL_S");
  app.add_option("--tls-cert", options.tls_cert_file,
                 "PEM certificate chain; with --tls-key serves TLS instead of plain text")
      ->envname("AURA_TLS_CERT");
  app.add_option("--tls-key", options.tls_key_file, "PEM private key of --tls-cert")
      ->envname("AURA_TLS_KEY");
  app.add_option("--auth-token-file", options.auth_token_file,
                 "file holding a bearer token; calls without \"authorization: Bearer <token>\" "
                 "get UNAUTHENTICATED")
      ->envname("AURA_AUTH_TOKEN_FILE");
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error")
      ->envname("AURA_LOG_LEVEL");
  CLI11_PARSE(app, argc, argv);
  spdlog::set_level(spdlog::level::from_str(log_level));

  // Block the shutdown signals in every thread (gRPC's and TBB's inherit this mask), and
  // take them synchronously below with sigwait: no async-signal-safety puzzles.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  if (absl::Status s = options.Validate(); !s.ok()) {
    std::fprintf(stderr, "aura-server: %s\n", std::string(s.message()).c_str());
    return 2;
  }
  auto registry = aura::server::CharacterRegistry::LoadDirectory(assets, build_cast);
  if (!registry.ok()) {
    spdlog::error("{}", std::string(registry.status().message()));
    return 1;
  }
  auto server = aura::server::AuraServer::Start(options, *registry,
                                                aura::server::AuraEngineFactory(*registry));
  if (!server.ok()) {
    spdlog::error("{}", std::string(server.status().message()));
    return 1;
  }

  int signal = 0;
  sigwait(&signals, &signal);
  spdlog::info("aura-server: received {}", signal == SIGINT ? "SIGINT" : "SIGTERM");
  // Backstop: an engine that ignores its stop token must not keep the process alive.
  std::thread([grace = options.shutdown_grace_s] {
    std::this_thread::sleep_for(std::chrono::duration<double>(grace + 10));
    std::fprintf(stderr, "aura-server: shutdown did not complete in time; exiting\n");
    std::_Exit(3);
  }).detach();
  (*server)->Shutdown();
  return 0;
}
