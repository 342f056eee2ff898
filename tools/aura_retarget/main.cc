// aura-retarget: retargets a two-person BVH clip pair onto two target characters, keeping the
// interaction (paper sections 5 and 6), and writes one BVH per target plus a quality report.
//
//   aura-retarget --source A.bvh B.bvh --targets NAME_A NAME_B --assets DIR --out OUTDIR
//                 [--method aura|no-spatial|naive] [--report report.json]
//                 [--source-scale S | --source-height M]
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>
#include <tbb/global_control.h>

#include "core/retarget/batch_retarget.h"

int main(int argc, char** argv) {
  CLI::App app{"aura-retarget: two-person motion retargeting that keeps the interaction"};
  aura::BatchRequest request;
  std::vector<std::string> sources, targets, source_characters;
  std::string method = "aura", report_path;
  int threads = 0;
  bool quiet = false;
  app.add_option("--source", sources,
                 "the two source files (actor A, actor B), one world frame: BVH, or a capture "
                 "rig's joint positions as CSV (*.csv: time_s then JOINT.x,JOINT.y,JOINT.z "
                 "columns with Kinect v2 or Azure Kinect joint names; core/motion/position_clip.h)")
      ->required()
      ->expected(2)
      ->check(CLI::ExistingFile);
  app.add_option("--targets", targets, "target character names (A, B) in the asset directory")
      ->required()
      ->expected(2);
  app.add_option("--assets", request.assets_dir, "asset directory (aura-build cast --out DIR)")
      ->required()
      ->check(CLI::ExistingDirectory);
  app.add_option("--out", request.out_dir, "output directory for the retargeted BVH files")
      ->required();
  app.add_option("--method", method, "aura (default), no-spatial (Es off) or naive")
      ->check(CLI::IsMember({"aura", "no-spatial", "naive"}));
  app.add_option("--report", report_path, "write the quality report (JSON) here");
  app.add_option("--source-scale", request.source_scale,
                 "metres per file unit (BVH; joint-position CSV: default 1, Azure Kinect's "
                 "millimetres 0.001)")
      ->check(CLI::PositiveNumber);
  app.add_option("--source-height", request.source_height_m,
                 "the actors' stature in metres (sets the scale instead)")
      ->check(CLI::Range(0.5, 2.5));
  app.add_option("--source-characters", source_characters,
                 "use these characters for the actors instead of bodies fitted to their skeletons")
      ->expected(2);
  app.add_option("--max-frames", request.max_frames, "retarget at most this many frames")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--frame-step", request.frame_step, "use every n-th source frame")
      ->check(CLI::PositiveNumber);
  app.add_option("--function-tolerance", request.session.function_tolerance,
                 "end a frame's solve when a step lowers the cost by less than this fraction "
                 "(default 1e-3)")
      ->check(CLI::Range(1e-12, 0.5));
  app.add_option("--iterations", request.session.max_iterations, "LM iterations per frame")
      ->check(CLI::Range(1, 200));
  app.add_option("--temporal-blend", request.session.temporal_blend,
                 "paper's interpolation with the previous frame: 1 = off, 0.5 = halfway")
      ->check(CLI::Range(0.01, 1.0));
  app.add_option("--penetration-reweight", request.session.penetration_reweight,
                 "after the solve, raise the weight of contacts that ended inside the partner by "
                 "this and solve again (1 = off)")
      ->check(CLI::Range(1.0, 1e6));
  app.add_option("--penetration-rounds", request.session.penetration_rounds,
                 "re-solves per frame at most for --penetration-reweight")
      ->check(CLI::Range(0, 10));
  app.add_option("--guard-rounds", request.session.guard_rounds,
                 "penetration guard: after the solve, target skin vertices inside the other target "
                 "get a one-sided constraint out to the partner's surface and the frame is "
                 "solved again, at most this many times (0 = off)")
      ->capture_default_str()
      ->check(CLI::Range(0, 10));
  app.add_option("--guard-weight", request.session.guard_weight,
                 "weight of the penetration guard's constraints, times the frame's mean Es weight")
      ->capture_default_str()
      ->check(CLI::Range(1e-3, 1e6));
  app.add_option("--smoothness", request.session.weights.smoothness,
                 "weight of the optional temporal smoothness energy (0 = off)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--lambda-s", request.session.weights.interaction, "weight of Es (eq. 9)");
  std::string falloff = aura::InteractionFalloffName(request.session.interaction_falloff);
  app.add_option("--interaction-falloff", falloff,
                 "how the weight of an interaction point falls off with its depth S in the "
                 "partner's aura (eq. 10): contact = (1 - S)^4, paper = 1 - S^2")
      ->capture_default_str()
      ->check(CLI::IsMember({"contact", "paper"}));
  app.add_option("--lambda-d", request.session.weights.direction, "weight of Ed (eq. 11)");
  app.add_option("--lambda-b", request.session.weights.root, "weight of Eb (eq. 12)");
  app.add_option("--lambda-g", request.session.weights.contact, "weight of Eg (eq. 13)");
  app.add_option("--lambda-theta", request.session.weights.joint_angle, "weight of Etheta (eq. 14)");
  CLI::Option* query_spacing =
      app.add_option("--query-spacing", request.collision.query_spacing_m,
                     "spacing in metres of the source skin vertices located in the partner's "
                     "aura (0.03; hands at half of it; 0 = every vertex)")
          ->check(CLI::NonNegativeNumber);
  app.add_option("--threads", threads, "worker threads (default: all cores)")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--quiet", quiet, "no progress on stderr");
  CLI11_PARSE(app, argc, argv);
  if (query_spacing->count() > 0) {
    request.collision.hand_query_spacing_m = request.collision.query_spacing_m / 2;
  }

  request.sources = {sources[0], sources[1]};
  request.targets = {targets[0], targets[1]};
  if (!source_characters.empty()) request.source_characters = {source_characters[0], source_characters[1]};
  aura::ParseRetargetMethod(method, &request.session.method);
  aura::ParseInteractionFalloff(falloff, &request.session.interaction_falloff);
  std::unique_ptr<tbb::global_control> limit;
  if (threads > 0) {
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                  threads);
  }
  auto progress = [quiet](std::string_view m) {
    if (!quiet) std::fprintf(stderr, "aura-retarget: %.*s\n", static_cast<int>(m.size()), m.data());
  };
  absl::StatusOr<aura::BatchResult> result = aura::RunBatchRetarget(request, progress);
  if (!result.ok()) {
    std::fprintf(stderr, "aura-retarget: error: %s\n", std::string(result.status().message()).c_str());
    return 1;
  }
  if (!report_path.empty()) {
    std::ofstream out(report_path, std::ios::trunc);
    out << result->report.dump(2) << '\n';
    if (!out.flush()) {
      std::fprintf(stderr, "aura-retarget: error: cannot write %s\n", report_path.c_str());
      return 1;
    }
  }
  const auto& r = result->report;
  std::printf("%s -> %s, %s: %d frames\n", method.c_str(), targets[0].c_str(), targets[1].c_str(),
              r.value("frames", 0));
  std::printf("  contact_preservation %s, penetration max %s cm (source %s cm), "
              "interaction error %s cm (p95 %s), bone direction error %s deg\n",
              r["contact_preservation"].dump().c_str(), r["penetration_cm"]["max"].dump().c_str(),
              r["penetration_cm"]["source_max"].dump().c_str(),
              r["interaction_error_cm"]["weighted_mean"].dump().c_str(),
              r["interaction_error_cm"]["p95"].dump().c_str(),
              r["bone_direction_error_deg"]["mean"].dump().c_str());
  std::printf("  per frame p50 %s ms, p99 %s ms; wrote %s, %s\n",
              r["time_ms"]["per_frame"]["p50"].dump().c_str(),
              r["time_ms"]["per_frame"]["p99"].dump().c_str(), result->output_bvh[0].c_str(),
              result->output_bvh[1].c_str());
  return 0;
}
