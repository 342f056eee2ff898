// aura-client: streams a two-person BVH pair through an aura-server and writes the retargeted
// BVH files, like aura-retarget does in batch, plus send -> receive latency percentiles.
//
//   aura-client --target localhost:50051 --source a.bvh b.bvh --targets tall short --out OUT
//               [--source-characters average_man average_woman] [--policy latest|queue]
//               [--as-fast-as-possible] [--token-file F] [--tls-ca ca.pem] [--json]
//
// A stream's session starts from the same options (core/retarget/session_options.h, the
// penetration guard off unless --guard-rounds asks for it) as aura-retarget's, and the options
// both programs take (--guard-rounds, --interaction-falloff) mean the same. So with
// --source-characters (the same source bodies) and --policy queue (no frame dropped), the
// same input and the same options give aura-retarget's output.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "clients/cpp/characters.h"
#include "clients/cpp/latency_stats.h"
#include "clients/cpp/pose_stream.h"
#include "clients/cpp/source_motion.h"
#include "core/motion/canonical_clip.h"

namespace {

using aura::client::FetchedCharacter;

struct Flags {
  aura::client::ChannelConfig channel;
  std::vector<std::string> sources, targets, source_characters;
  double source_scale = 0, source_height = 0;
  bool paced = false;  // the default; only excludes --as-fast-as-possible
  bool as_fast_as_possible = false;
  std::string policy = "latest";
  uint32_t queue_capacity = 0;
  std::string out_dir;
  int64_t max_frames = 0;
  int64_t cancel_after = -1;
  double deadline_s = 600;
  std::string label = "aura-client";
  uint32_t guard_rounds = 0;
  std::string falloff = "contact";
  bool json = false;
};

int Fail(const absl::Status& s) {
  std::fprintf(stderr, "aura-client: error: %s\n", std::string(s.ToString()).c_str());
  return 1;
}

// Who performs each actor: named characters, or skeletons fitted to the BVH rest offsets and
// described to the server (which builds bodies for them, as aura-retarget does by default).
absl::Status DescribeSources(const Flags& flags, const aura::client::Connection& connection,
                             aura::v1::Retargeter::Stub& stub, const aura::client::SourcePair& pair,
                             const std::string& family, aura::v1::SessionOpen* session,
                             std::array<aura::Skeleton, 2>* skeletons) {
  std::array<aura::v1::SourceActor*, 2> actors = {session->mutable_source_a(),
                                                  session->mutable_source_b()};
  if (!flags.source_characters.empty()) {
    for (int i = 0; i < 2; ++i) {
      absl::StatusOr<FetchedCharacter> c =
          aura::client::FetchCharacter(connection, stub, flags.source_characters[i]);
      if (!c.ok()) return c.status();
      (*skeletons)[i] = c->skeleton;
      actors[i]->set_character(flags.source_characters[i]);
    }
    return absl::OkStatus();
  }
  absl::StatusOr<FetchedCharacter> tmpl = aura::client::FetchFamilyTemplate(connection, stub, family);
  if (!tmpl.ok()) return tmpl.status();
  absl::StatusOr<std::array<aura::Skeleton, 2>> fitted =
      aura::client::FitActorSkeletons(pair, tmpl->skeleton);
  if (!fitted.ok()) return fitted.status();
  *skeletons = *fitted;
  for (int i = 0; i < 2; ++i) {
    aura::v1::SourceSkeletonDescription* d = actors[i]->mutable_skeleton();
    d->set_layout(aura::v1::CANONICAL_52);
    for (int j = 0; j < aura::kNumJoints; ++j) {
      aura::v1::Vec3* p = d->add_rest_joint_positions();
      p->set_x((*fitted)[i].rest_positions(j, 0));
      p->set_y((*fitted)[i].rest_positions(j, 1));
      p->set_z((*fitted)[i].rest_positions(j, 2));
    }
  }
  return absl::OkStatus();
}

// One BVH per target, named as aura-retarget names them; dropped frames are simply absent.
absl::Status WriteOutputs(const Flags& flags, const std::array<FetchedCharacter, 2>& targets,
                          const aura::client::StreamOutcome& outcome, double frame_time_s) {
  std::error_code ec;
  std::filesystem::create_directories(flags.out_dir, ec);
  if (ec) return absl::UnavailableError("cannot create " + flags.out_dir);
  for (int i = 0; i < 2; ++i) {
    std::vector<aura::Pose> poses;
    poses.reserve(outcome.answers.size());
    for (const auto& a : outcome.answers) poses.push_back(a.targets[i]);
    std::string stem = flags.targets[i];
    if (flags.targets[0] == flags.targets[1]) stem += i == 0 ? "_a" : "_b";
    const std::string path = (std::filesystem::path(flags.out_dir) / (stem + ".bvh")).string();
    const aura::BvhClip clip = aura::MakeCanonicalClip(targets[i].skeleton, poses, frame_time_s);
    if (absl::Status s = aura::WriteBvhFile(clip, path); !s.ok()) return s;
    std::fprintf(stderr, "aura-client: wrote %s (%zu frames)\n", path.c_str(), poses.size());
  }
  return absl::OkStatus();
}

void AddFlags(CLI::App& app, Flags& flags) {
  app.add_option("--target", flags.channel.target, "server HOST:PORT")->required();
  app.add_option("--source", flags.sources, "the two source BVH files (actor A, actor B)")
      ->required()->expected(2)->check(CLI::ExistingFile);
  app.add_option("--targets", flags.targets, "target character names (A, B)")->required()->expected(2);
  app.add_option("--source-characters", flags.source_characters,
                 "registered characters performing the source (default: skeletons fitted to "
                 "the BVH, described to the server)")->expected(2);
  app.add_option("--source-scale", flags.source_scale, "metres per BVH file unit")
      ->check(CLI::PositiveNumber);
  app.add_option("--source-height", flags.source_height, "the actors' stature in metres")
      ->check(CLI::Range(0.5, 2.5));
  CLI::Option* paced_flag =
      app.add_flag("--paced", flags.paced, "send at the clip's frame rate (default)");
  app.add_flag("--as-fast-as-possible", flags.as_fast_as_possible,
               "send as fast as gRPC flow control allows")->excludes(paced_flag);
  app.add_option("--policy", flags.policy,
                 "latest (real time: the server drops what it cannot keep up with) or queue "
                 "(lossless)")->check(CLI::IsMember({"latest", "queue"}));
  app.add_option("--queue-capacity", flags.queue_capacity, "queue policy: frames that may wait (0: server default)");
  app.add_option("--token-file", flags.channel.token_file, "bearer token file");
  app.add_option("--tls-ca", flags.channel.tls_ca_file, "PEM CA certificates; enables TLS");
  app.add_option("--out", flags.out_dir, "write <target>.bvh files here");
  app.add_option("--max-frames", flags.max_frames, "stream at most this many frames (0: all)");
  app.add_option("--cancel-after", flags.cancel_after,
                 "abandon the stream after sending this many frames (testing)");
  app.add_option("--deadline-s", flags.deadline_s, "deadline of the whole stream, seconds");
  app.add_option("--label", flags.label, "shown in the server's logs");
  app.add_option("--guard-rounds", flags.guard_rounds,
                 "penetration guard rounds per frame on the server (0 = off, as in aura-retarget; "
                 "each costs about a frame's solve in close contact)")
      ->capture_default_str()
      ->check(CLI::Range(0, 4));
  app.add_option("--interaction-falloff", flags.falloff,
                 "weight profile of interaction points (eq. 10): contact = (1 - S)^4, paper = "
                 "1 - S^2")
      ->capture_default_str()
      ->check(CLI::IsMember({"contact", "paper"}));
  app.add_flag("--json", flags.json, "print the figures as JSON on stdout");
}

absl::StatusOr<std::array<FetchedCharacter, 2>> FetchTargets(
    const Flags& flags, const aura::client::Connection& connection,
    aura::v1::Retargeter::Stub& stub) {
  std::array<FetchedCharacter, 2> targets;
  for (int i = 0; i < 2; ++i) {
    absl::StatusOr<FetchedCharacter> t =
        aura::client::FetchCharacter(connection, stub, flags.targets[i]);
    if (!t.ok()) return t.status();
    targets[i] = *std::move(t);
  }
  return targets;
}

// The session message, but for its sources (DescribeSources).
aura::v1::SessionOpen SessionMessage(const Flags& flags, const aura::client::SourcePair& pair) {
  aura::v1::SessionOpen session;
  session.set_target_a(flags.targets[0]);
  session.set_target_b(flags.targets[1]);
  session.set_overload_policy(flags.policy == "queue" ? aura::v1::QUEUE : aura::v1::LATEST_ONLY);
  session.set_queue_capacity(flags.queue_capacity);
  session.set_label(flags.label);
  session.set_frame_rate_hz(1.0 / pair.frame_time_s);
  session.set_penetration_guard_rounds(flags.guard_rounds);
  session.set_interaction_falloff(flags.falloff == "paper" ? aura::v1::PAPER_FALLOFF
                                                           : aura::v1::CONTACT_FALLOFF);
  return session;
}

aura::client::StreamPlan PlanOf(const Flags& flags, const aura::client::SourcePair& pair,
                                int64_t source_frames) {
  aura::client::StreamPlan plan;
  plan.frames = source_frames;
  if (flags.max_frames > 0) plan.frames = std::min(plan.frames, flags.max_frames);
  plan.fps = flags.as_fast_as_possible ? 0 : 1.0 / pair.frame_time_s;
  plan.deadline = std::chrono::milliseconds(static_cast<int64_t>(flags.deadline_s * 1e3));
  plan.keep_poses = !flags.out_dir.empty();
  plan.cancel_after = flags.cancel_after;
  return plan;
}

// The stream's figures on stderr, and with --json on stdout.
void PrintFigures(const Flags& flags, const aura::client::StreamOutcome& outcome) {
  const aura::client::LatencySummary latency = aura::client::Summarize(outcome.latency_us);
  const aura::client::LatencySummary solve = aura::client::Summarize(outcome.solve_us);
  std::fprintf(stderr,
               "aura-client: %lld sent, %lld answered, %llu dropped in %.2f s; latency p50 %.2f "
               "ms, p95 %.2f, p99 %.2f, max %.2f; server solve p50 %.2f ms\n",
               static_cast<long long>(outcome.sent), static_cast<long long>(outcome.received),
               static_cast<unsigned long long>(outcome.frames_dropped), outcome.seconds,
               latency.p50_ms, latency.p95_ms, latency.p99_ms, latency.max_ms, solve.p50_ms);
  if (!flags.json) return;
  nlohmann::json j = {
      {"sent", outcome.sent},
      {"received", outcome.received},
      {"frames_dropped", outcome.frames_dropped},
      {"guarded_vertices", outcome.guarded_vertices},
      {"seconds", outcome.seconds},
      {"status", outcome.status.ok() ? "OK" : std::string(outcome.status.ToString())},
      {"latency", aura::client::ToJson(latency)},
      {"server_solve", aura::client::ToJson(solve)}};
  std::printf("%s\n", j.dump(2).c_str());
}

}  // namespace

int main(int argc, char** argv) {
  Flags flags;
  CLI::App app{"aura-client: stream a two-person BVH pair through aura-server"};
  AddFlags(app, flags);
  CLI11_PARSE(app, argc, argv);

  absl::StatusOr<aura::client::Connection> connection =
      aura::client::Connection::Open(flags.channel);
  if (!connection.ok()) return Fail(connection.status());
  auto stub = aura::v1::Retargeter::NewStub(connection->channel());

  absl::StatusOr<aura::client::SourcePair> pair = aura::client::LoadSourcePair(
      {flags.sources[0], flags.sources[1]}, flags.source_scale, flags.source_height);
  if (!pair.ok()) return Fail(pair.status());
  std::fprintf(stderr, "aura-client: source scale %.5f m per unit, %s\n", pair->scale_m_per_unit,
               pair->scale_rule.c_str());

  absl::StatusOr<std::array<FetchedCharacter, 2>> targets = FetchTargets(flags, *connection, *stub);
  if (!targets.ok()) return Fail(targets.status());
  aura::v1::SessionOpen session = SessionMessage(flags, *pair);
  std::array<aura::Skeleton, 2> source_skeletons;
  if (absl::Status s = DescribeSources(flags, *connection, *stub, *pair, (*targets)[0].family,
                                       &session, &source_skeletons);
      !s.ok()) {
    return Fail(s);
  }
  absl::StatusOr<std::array<std::vector<aura::Pose>, 2>> sources =
      aura::client::SourcePoses(*pair, source_skeletons);
  if (!sources.ok()) return Fail(sources.status());

  const aura::client::StreamPlan plan =
      PlanOf(flags, *pair, static_cast<int64_t>((*sources)[0].size()));
  const aura::client::StreamOutcome outcome =
      aura::client::RunPoseStream(*connection, *stub, session, *sources, plan);
  PrintFigures(flags, outcome);
  if (!outcome.status.ok()) return Fail(outcome.status);
  if (plan.keep_poses) {
    if (absl::Status s = WriteOutputs(flags, *targets, outcome, pair->frame_time_s); !s.ok()) {
      return Fail(s);
    }
  }
  return 0;
}
