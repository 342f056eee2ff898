// aura-retarget: retargets a two-person BVH clip pair onto two target characters, keeping the
// interaction (paper sections 5 and 6), and writes one BVH per target plus a quality report.
//
//   aura-retarget --source A.bvh B.bvh --targets NAME_A NAME_B --assets DIR --out OUTDIR
//                 [--method aura|no-spatial|naive] [--report report.json]
//                 [--source-scale S | --source-height M] [--guard-rounds 2]
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>
#include <tbb/global_control.h>

#include "core/retarget/batch_retarget.h"

namespace {

// What the command line sets besides the request itself.
struct Flags {
  std::vector<std::string> sources, targets, source_characters;
  std::string method = "aura", falloff, report_path;
  int threads = 0;
  bool quiet = false;
  CLI::Option* query_spacing = nullptr;
};

// The inputs, outputs and run flags.
void AddRunOptions(CLI::App& app, aura::BatchRequest& request, Flags& flags) {
  app.add_option("--source", flags.sources,
                 "the two source files (actor A, actor B), one world frame: BVH, or a capture "
                 "rig's joint positions as CSV (*.csv: time_s then JOINT.x,JOINT.y,JOINT.z "
                 "columns with Kinect v2 or Azure Kinect joint names; core/motion/position_clip.h)")
      ->required()
      ->expected(2)
      ->check(CLI::ExistingFile);
  app.add_option("--targets", flags.targets, "target character names (A, B) in the asset directory")
      ->required()
      ->expected(2);
  app.add_option("--assets", request.assets_dir, "asset directory (aura-build cast --out DIR)")
      ->required()
      ->check(CLI::ExistingDirectory);
  app.add_option("--out", request.out_dir, "output directory for the retargeted BVH files")
      ->required();
  app.add_option("--report", flags.report_path, "write the quality report (JSON) here");
  app.add_option("--source-scale", request.source_scale,
                 "metres per file unit (BVH; joint-position CSV: default 1, Azure Kinect's "
                 "millimetres 0.001)")
      ->check(CLI::PositiveNumber);
  app.add_option("--source-height", request.source_height_m,
                 "the actors' stature in metres (sets the scale instead)")
      ->check(CLI::Range(0.5, 2.5));
  app.add_option("--source-characters", flags.source_characters,
                 "use these characters for the actors instead of bodies fitted to their skeletons")
      ->expected(2);
  app.add_option("--max-frames", request.max_frames, "retarget at most this many frames")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--frame-step", request.frame_step, "use every n-th source frame")
      ->check(CLI::PositiveNumber);
  app.add_option("--threads", flags.threads, "worker threads (default: all cores)")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--quiet", flags.quiet, "no progress on stderr");
}

// The session's options (session_options.h), at the defaults a stream gets too.
void AddSessionOptions(CLI::App& app, aura::SessionOptions& session, Flags& flags) {
  app.add_option("--method", flags.method, "aura (default), no-spatial (Es off) or naive")
      ->check(CLI::IsMember({"aura", "no-spatial", "naive"}));
  app.add_option("--function-tolerance", session.function_tolerance,
                 "end a frame's solve when a step lowers the cost by less than this fraction")
      ->capture_default_str()
      ->check(CLI::Range(1e-12, 0.5));
  app.add_option("--iterations", session.max_iterations, "LM iterations per frame")
      ->capture_default_str()
      ->check(CLI::Range(1, 200));
  app.add_option("--temporal-blend", session.temporal_blend,
                 "paper's interpolation with the previous frame: 1 = off, 0.5 = halfway")
      ->check(CLI::Range(0.01, 1.0));
  app.add_option("--penetration-reweight", session.penetration_reweight,
                 "after the solve, raise the weight of contacts that ended inside the partner by "
                 "this and solve again (1 = off)")
      ->check(CLI::Range(1.0, 1e6));
  app.add_option("--penetration-rounds", session.penetration_rounds,
                 "re-solves per frame at most for --penetration-reweight")
      ->check(CLI::Range(0, 10));
  app.add_option("--guard-rounds", session.guard_rounds,
                 "penetration guard: after the solve, target skin vertices inside the other target "
                 "get a one-sided constraint out to the partner's surface and the frame is "
                 "solved again, at most this many times (0 = off, as in a stream; 2 takes the "
                 "hugs' deepest penetration down by about a centimetre)")
      ->capture_default_str()
      ->check(CLI::Range(0, 10));
  app.add_option("--guard-weight", session.guard_weight,
                 "weight of the penetration guard's constraints, times the frame's mean Es weight")
      ->capture_default_str()
      ->check(CLI::Range(1e-3, 1e6));
  // An energy weight of eq. (8): SessionOptions::Validate's range, stated on the flag.
  const auto add_weight = [&app](const char* flag, double& weight, const char* help) {
    app.add_option(flag, weight, help)->capture_default_str()->check(CLI::Range(0.0, 1e6));
  };
  add_weight("--smoothness", session.weights.smoothness,
             "weight of the optional temporal smoothness energy (0 = off)");
  add_weight("--lambda-s", session.weights.interaction, "weight of Es (eq. 9)");
  flags.falloff = aura::InteractionFalloffName(session.interaction_falloff);
  app.add_option("--interaction-falloff", flags.falloff,
                 "how the weight of an interaction point falls off with its depth S in the "
                 "partner's aura (eq. 10): contact = (1 - S)^4, paper = 1 - S^2")
      ->capture_default_str()
      ->check(CLI::IsMember({"contact", "paper"}));
  add_weight("--lambda-d", session.weights.direction, "weight of Ed (eq. 11)");
  add_weight("--lambda-b", session.weights.root, "weight of Eb (eq. 12)");
  add_weight("--lambda-g", session.weights.contact, "weight of Eg (eq. 13)");
  add_weight("--lambda-theta", session.weights.joint_angle, "weight of Etheta (eq. 14)");
  flags.query_spacing =
      app.add_option("--query-spacing", session.query_spacing.body_m,
                     "spacing in metres of the source skin vertices located in the partner's "
                     "aura (hands at half of it; 0 = every vertex)")
          ->capture_default_str()
          ->check(CLI::NonNegativeNumber);
}

// What the parsed flags add to the request.
void ApplyFlags(const Flags& flags, aura::BatchRequest& request) {
  if (flags.query_spacing->count() > 0) {
    request.session.query_spacing.hand_m = request.session.query_spacing.body_m / 2;
  }
  request.sources = {flags.sources[0], flags.sources[1]};
  request.targets = {flags.targets[0], flags.targets[1]};
  if (!flags.source_characters.empty()) {
    request.source_characters = {flags.source_characters[0], flags.source_characters[1]};
  }
  aura::ParseRetargetMethod(flags.method, &request.session.method);
  aura::ParseInteractionFalloff(flags.falloff, &request.session.interaction_falloff);
}

bool WriteReport(const std::string& path, const nlohmann::json& report) {
  std::ofstream out(path, std::ios::trunc);
  out << report.dump(2) << '\n';
  if (out.flush()) return true;
  std::fprintf(stderr, "aura-retarget: error: cannot write %s\n", path.c_str());
  return false;
}

void PrintSummary(const Flags& flags, const aura::BatchResult& result) {
  const auto& r = result.report;
  std::printf("%s -> %s, %s: %d frames\n", flags.method.c_str(), flags.targets[0].c_str(),
              flags.targets[1].c_str(), r.value("frames", 0));
  std::printf("  contact_preservation %s, penetration max %s cm (source %s cm), "
              "interaction error %s cm (p95 %s), bone direction error %s deg\n",
              r["contact_preservation"].dump().c_str(), r["penetration_cm"]["max"].dump().c_str(),
              r["penetration_cm"]["source_max"].dump().c_str(),
              r["interaction_error_cm"]["weighted_mean"].dump().c_str(),
              r["interaction_error_cm"]["p95"].dump().c_str(),
              r["bone_direction_error_deg"]["mean"].dump().c_str());
  std::printf("  per frame p50 %s ms, p99 %s ms; wrote %s, %s\n",
              r["time_ms"]["per_frame"]["p50"].dump().c_str(),
              r["time_ms"]["per_frame"]["p99"].dump().c_str(), result.output_bvh[0].c_str(),
              result.output_bvh[1].c_str());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"aura-retarget: two-person motion retargeting that keeps the interaction"};
  aura::BatchRequest request;
  Flags flags;
  AddRunOptions(app, request, flags);
  AddSessionOptions(app, request.session, flags);
  CLI11_PARSE(app, argc, argv);
  ApplyFlags(flags, request);

  std::unique_ptr<tbb::global_control> limit;
  if (flags.threads > 0) {
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                  flags.threads);
  }
  auto progress = [quiet = flags.quiet](std::string_view m) {
    if (!quiet) std::fprintf(stderr, "aura-retarget: %.*s\n", static_cast<int>(m.size()), m.data());
  };
  absl::StatusOr<aura::BatchResult> result = aura::RunBatchRetarget(request, progress);
  if (!result.ok()) {
    std::fprintf(stderr, "aura-retarget: error: %s\n",
                 std::string(result.status().message()).c_str());
    return 1;
  }
  if (!flags.report_path.empty() && !WriteReport(flags.report_path, result->report)) return 1;
  PrintSummary(flags, *result);
  return 0;
}
