// aura-load: a bounded load generator for a loopback aura-server.
//
//   aura-load --target 127.0.0.1:50051 --streams 4 --fps 60 --seconds 60 --scene hug
//             [--scene-assets CAST_DIR] [--ramp-seconds 5] [--align-phases]
//             [--policy latest|queue] [--json]
//   aura-load --target 127.0.0.1:50051 --streams 16 --fps 30 --seconds 20 --source a.bvh b.bvh
//
// Prints p50/p95/p99/max send -> receive latency, the server's solve time, their difference
// (transport and queueing overhead), achieved frames/s, failed streams and dropped frames.
// The table goes to stderr with --json (JSON alone on stdout), else to stdout.
#include <cstdio>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "clients/cpp/characters.h"
#include "clients/cpp/source_motion.h"
#include "clients/load/load_report.h"
#include "clients/load/load_run.h"
#include "clients/load/scene_source.h"

namespace {

int Fail(const std::string& message) {
  std::fprintf(stderr, "aura-load: error: %s\n", message.c_str());
  return 1;
}

// A load generator aimed at someone else's production server is an incident, not a test.
bool IsLoopback(const std::string& target) {
  const std::string host = target.substr(0, target.rfind(':'));
  return host == "localhost" || host == "[::1]" || host == "ipv4:127.0.0.1" ||
         host.rfind("127.", 0) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  aura::client::ChannelConfig channel;
  aura::load::LoadPlan plan;
  aura::load::SceneRequest scene;
  scene.cache_dir = "/tmp/aura-load-scenes";
  std::vector<std::string> sources, targets = {"tall", "short"};
  std::vector<std::string> source_characters = {"average_man", "average_woman"};
  std::string policy = "latest";
  double source_scale = 0, source_height = 0;
  bool json = false;

  CLI::App app{"aura-load: N concurrent Retarget streams at R frames/s for T seconds (loopback)"};
  app.add_option("--target", channel.target, "server HOST:PORT (loopback only)")->required();
  app.add_option("--streams", plan.streams, "concurrent streams")->check(CLI::Range(1, 256));
  app.add_option("--fps", plan.fps, "frames per second per stream")->check(CLI::Range(0.1, 240.0));
  app.add_option("--seconds", plan.seconds, "length of each stream")->check(CLI::Range(0.1, 3600.0));
  app.add_option("--ramp-seconds", plan.ramp_seconds, "open the streams evenly over this time")
      ->check(CLI::Range(0.0, 600.0));
  app.add_flag("--align-phases", plan.align_phases,
               "every stream sends at the same instants (a burst); default: stream k is offset by "
               "k/N of a frame period, as independent clients are");
  auto* scene_opt = app.add_option("--scene", scene.kind, "an aura-scene kind: hug, shoulder-rub, handshake, punch");
  auto* source_opt = app.add_option("--source", sources, "or a two-person BVH pair (A, B)")
                         ->expected(2)->check(CLI::ExistingFile)->excludes(scene_opt);
  app.add_option("--scene-dir", scene.cache_dir, "cache of authored scenes");
  app.add_option("--scene-assets", scene.assets_dir, "asset directory for aura-scene (else it builds the cast)");
  app.add_option("--scene-seconds", scene.seconds, "length of an authored scene (it is looped)");
  app.add_option("--targets", targets, "target characters (A, B)")->expected(2);
  app.add_option("--source-characters", source_characters, "characters performing the source")->expected(2);
  app.add_option("--source-scale", source_scale, "metres per BVH unit")->check(CLI::PositiveNumber);
  app.add_option("--source-height", source_height, "actors' stature, metres")->check(CLI::Range(0.5, 2.5));
  app.add_option("--policy", policy, "latest (drops, default) or queue (lossless)")
      ->check(CLI::IsMember({"latest", "queue"}));
  app.add_option("--token-file", channel.token_file, "bearer token file");
  app.add_option("--tls-ca", channel.tls_ca_file, "PEM CA certificates; enables TLS");
  app.add_flag("--json", json, "JSON on stdout (the table goes to stderr)");
  CLI11_PARSE(app, argc, argv);

  if (!IsLoopback(channel.target)) return Fail("--target must be a loopback address (127.x, localhost, [::1])");
  std::string scene_name;
  if (*source_opt) {
    scene_name = sources[0] + " " + sources[1];
  } else {
    if (scene.kind.empty()) scene.kind = "hug";
    scene.fps = plan.fps;
    absl::StatusOr<std::array<std::string, 2>> clips = aura::load::SceneClips(scene);
    if (!clips.ok()) return Fail(std::string(clips.status().message()));
    sources = {(*clips)[0], (*clips)[1]};
    scene_name = scene.kind;
  }

  absl::StatusOr<aura::client::Connection> connection = aura::client::Connection::Open(channel);
  if (!connection.ok()) return Fail(std::string(connection.status().message()));
  if (!connection->WaitReady(std::chrono::seconds(10))) return Fail("cannot connect to " + channel.target);
  auto stub = aura::v1::Retargeter::NewStub(connection->channel());
  absl::StatusOr<aura::client::SourcePair> pair =
      aura::client::LoadSourcePair({sources[0], sources[1]}, source_scale, source_height);
  if (!pair.ok()) return Fail(std::string(pair.status().message()));
  std::array<aura::Skeleton, 2> skeletons;
  for (int i = 0; i < 2; ++i) {
    auto c = aura::client::FetchCharacter(*connection, *stub, source_characters[i]);
    if (!c.ok()) return Fail(std::string(c.status().message()));
    skeletons[i] = c->skeleton;
  }
  absl::StatusOr<std::array<std::vector<aura::Pose>, 2>> poses = aura::client::SourcePoses(*pair, skeletons);
  if (!poses.ok()) return Fail(std::string(poses.status().message()));

  plan.session.mutable_source_a()->set_character(source_characters[0]);
  plan.session.mutable_source_b()->set_character(source_characters[1]);
  plan.session.set_target_a(targets[0]);
  plan.session.set_target_b(targets[1]);
  plan.session.set_overload_policy(policy == "queue" ? aura::v1::QUEUE : aura::v1::LATEST_ONLY);
  plan.session.set_label("aura-load");
  plan.session.set_frame_rate_hz(plan.fps);

  const aura::load::LoadResult result = aura::load::RunLoad(*connection, plan, *poses);
  const nlohmann::json report = aura::load::LoadJson(plan, channel.target, scene_name, result);
  const std::string table = aura::load::LoadTable(report);
  if (json) {
    std::fputs(table.c_str(), stderr);
    std::printf("%s\n", report.dump(2).c_str());
  } else {
    std::fputs(table.c_str(), stdout);
  }
  return result.streams_failed == 0 && result.server_stats_ok ? 0 : 3;
}
