#include "core/retarget/batch_retarget.h"

#include <chrono>
#include <filesystem>
#include <optional>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "core/body/body_model.h"
#include "core/body/body_shape.h"
#include "core/character/asset_directory.h"
#include "core/character/character_builder.h"
#include "core/metrics/retarget_report.h"
#include "core/metrics/skin_meter.h"
#include "core/motion/bone_direction_retarget.h"
#include "core/motion/canonical_clip.h"
#include "core/motion/source_actor_skeleton.h"
#include "core/motion/source_skeleton.h"
#include "core/retarget/retarget_session.h"

namespace aura {
namespace {

constexpr double kAssumedStature_m = 1.70;

struct SourceClip {
  BvhClip clip;
  SourceSkeleton map;
};

absl::StatusOr<SourceClip> ReadSource(const std::string& path) {
  absl::StatusOr<BvhClip> clip = ReadBvhFile(path);
  if (!clip.ok()) return clip.status();
  absl::StatusOr<SourceSkeleton> map = AutoMapSourceSkeleton(*clip);
  if (!map.ok()) {
    return absl::Status(map.status().code(), absl::StrCat(path, ": ", map.status().message()));
  }
  return SourceClip{*std::move(clip), *std::move(map)};
}

// A body fitted to the actor's bone lengths, with the average man's girth, built into the
// template's family so that it shares the targets' aura topology.
absl::StatusOr<CharacterModelPtr> FitSourceCharacter(const SourceClip& source, double scale,
                                                     const BodyModel& body_model,
                                                     const FamilyTemplate& family,
                                                     const std::string& name) {
  absl::StatusOr<Skeleton> actor = EstimateSourceActorSkeleton(
      source.clip, source.map, scale, family.model.body.skeleton);
  if (!actor.ok()) return actor.status();
  // The actor's bone lengths on the family's rest directions: a body posed like the capture's
  // rest (a T-pose, say) would be too far from the template for its aura to follow.
  const Skeleton skeleton = WithBoneLengths(family.model.body.skeleton, actor->BoneLengths());
  const std::vector<BodyShape> cast = BuiltInCast();
  Body body = body_model.MakeBodyForSkeleton(skeleton, cast.front());
  body.name = name;
  absl::StatusOr<CharacterModel> model = BuildCharacterModel(family, std::move(body));
  if (!model.ok()) return model.status();
  return std::make_shared<const CharacterModel>(*std::move(model));
}

}  // namespace

absl::StatusOr<BatchResult> RunBatchRetarget(const BatchRequest& request,
                                             const BatchProgressFn& progress) {
  auto say = [&](const std::string& m) {
    if (progress) progress(m);
  };
  if (request.frame_step < 1) return absl::InvalidArgumentError("frame_step must be >= 1");
  if (std::string err = request.session.Validate(); !err.empty()) {
    return absl::InvalidArgumentError(err);
  }
  absl::StatusOr<AssetDirectory> assets = LoadAssetDirectory(request.assets_dir);
  if (!assets.ok()) return assets.status();

  std::array<SourceClip, 2> sources;
  for (int i = 0; i < 2; ++i) {
    absl::StatusOr<SourceClip> s = ReadSource(request.source_bvh[i]);
    if (!s.ok()) return s.status();
    sources[i] = *std::move(s);
    for (const std::string& w : sources[i].clip.warnings) say(request.source_bvh[i] + ": " + w);
  }

  // One scale for both actors: they share one world frame.
  std::string scale_rule;
  RetargetOptions motion_options;
  if (request.source_scale > 0) {
    motion_options.source_scale = request.source_scale;
    scale_rule = "given (--source-scale)";
  } else if (request.source_height_m > 0) {
    motion_options.source_height_m = request.source_height_m;
    scale_rule = absl::StrFormat("from a stated stature of %.3f m (--source-height)",
                                 request.source_height_m);
  } else if (sources[0].map.map_name == "canonical") {
    motion_options.source_scale = 1.0;
    scale_rule = "1 (canonical clip, metres)";
  } else {
    motion_options.source_height_m = kAssumedStature_m;
    scale_rule = absl::StrFormat(
        "assumed: a %.2f m stature (give --source-scale or --source-height)", kAssumedStature_m);
  }
  absl::StatusOr<double> scale = SourceScale(sources[0].clip, sources[0].map, motion_options);
  if (!scale.ok()) return scale.status();
  motion_options = RetargetOptions{*scale, 0, false};
  say(absl::StrFormat("source scale %.5f m per file unit, %s", *scale, scale_rule));

  // Targets and source characters, all of one family.
  std::array<RuntimeCharacter, 2> targets, source_characters;
  for (int i = 0; i < 2; ++i) {
    absl::StatusOr<CharacterModelPtr> t = assets->Find(request.targets[i]);
    if (!t.ok()) return t.status();
    targets[i] = MakeRuntimeCharacter(*t);
  }
  std::optional<BodyModel> body_model;
  std::vector<std::string> fallbacks;
  std::shared_ptr<const FamilyTemplate> family;
  for (int i = 0; i < 2; ++i) {
    if (!request.source_characters[i].empty()) {
      absl::StatusOr<CharacterModelPtr> s = assets->Find(request.source_characters[i]);
      if (!s.ok()) return s.status();
      source_characters[i] = MakeRuntimeCharacter(*s, request.collision);
      continue;
    }
    if (!family) {
      absl::StatusOr<CharacterModelPtr> tmpl = assets->FamilyTemplateOf(targets[i].model->family);
      if (!tmpl.ok()) return tmpl.status();
      say("fitting source bodies to the actors' skeletons (family " + (*tmpl)->family + ")");
      body_model.emplace(BodyModel::Build());
      family = FamilyTemplateFromModel(**tmpl);
    }
    absl::StatusOr<CharacterModelPtr> s =
        FitSourceCharacter(sources[i], *scale, *body_model, *family, i == 0 ? "source_a" : "source_b");
    if (!s.ok()) {
      // Some captures have proportions no body of the family can take on (the aura fit would
      // invert tets): use the family member closest in stature instead, and say so.
      absl::StatusOr<Skeleton> actor = EstimateSourceActorSkeleton(
          sources[i].clip, sources[i].map, *scale, family->model.body.skeleton);
      const double actor_height = actor.ok() ? actor->HeadJointHeight() : 0;
      CharacterModelPtr best;
      for (const auto& [name, model] : assets->characters) {
        if (model->family != family->family || name.rfind("template_", 0) == 0) continue;
        if (!best || std::abs(model->body.skeleton.HeadJointHeight() - actor_height) <
                         std::abs(best->body.skeleton.HeadJointHeight() - actor_height)) {
          best = model;
        }
      }
      if (!best) return s.status();
      say(absl::StrCat("actor ", i == 0 ? "A" : "B", ": no body fits its skeleton (",
                       s.status().message(), "); using ", best->body.name, " instead"));
      fallbacks.push_back(absl::StrCat(i == 0 ? "A" : "B", ": ", best->body.name));
      s = best;
    }
    source_characters[i] = MakeRuntimeCharacter(*s, request.collision);
  }

  // Source motion on the source characters' skeletons.
  std::array<RetargetedMotion, 2> motion;
  for (int i = 0; i < 2; ++i) {
    absl::StatusOr<RetargetedMotion> m = RetargetClip(
        sources[i].clip, sources[i].map, source_characters[i].model->body.skeleton, motion_options);
    if (!m.ok()) return m.status();
    motion[i] = *std::move(m);
  }
  int frames = static_cast<int>(std::min(motion[0].poses.size(), motion[1].poses.size()));
  if (motion[0].poses.size() != motion[1].poses.size()) {
    say(absl::StrFormat("the clips differ in length (%d and %d frames); using the first %d",
                        motion[0].poses.size(), motion[1].poses.size(), frames));
  }
  const double frame_time_s = motion[0].frame_time_s * request.frame_step;

  SessionOptions session_options = request.session;
  session_options.frame_time_s = frame_time_s;
  session_options.measure_interaction_error = true;
  absl::StatusOr<std::unique_ptr<RetargetSession>> session =
      RetargetSession::Create(source_characters, targets, session_options);
  if (!session.ok()) return session.status();

  metrics::ReportOptions report_options;
  report_options.frame_rate_hz = 1.0 / frame_time_s;
  report_options.foot_contact = session_options.foot_contact;
  for (int i = 0; i < 2; ++i) {
    report_options.source_skeletons[i] = source_characters[i].model->body.skeleton;
  }
  metrics::RetargetReport report(report_options);
  metrics::SkinMeter meter(source_characters[0].model->body.skin,
                           source_characters[1].model->body.skin, targets[0].model->body.skin,
                           targets[1].model->body.skin);
  std::array<Vertices, 4> skins;
  std::vector<metrics::WeightedError> errors;
  std::array<std::vector<Pose>, 2> out_poses;

  int used = 0;
  for (int f = 0; f < frames; f += request.frame_step) {
    if (request.max_frames > 0 && used >= request.max_frames) break;
    const auto frame_start = std::chrono::steady_clock::now();
    const FrameResult& r = (*session)->Process({motion[0].poses[f], motion[1].poses[f]});
    const double frame_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - frame_start)
            .count();
    (*session)->PoseWholeSources();  // the skin meter reads every source vertex
    for (int i = 0; i < 2; ++i) {
      out_poses[i].push_back(r.target[i]);
      skins[i] = (*session)->posed_source(i).skin_world();
      skins[2 + i] = (*session)->posed_target(i).skin_world();
    }
    const metrics::SkinFrameFigures skin = meter.Measure(skins[0], skins[1], skins[2], skins[3]);
    errors.clear();
    const auto points = (*session)->points();
    const auto point_errors = (*session)->point_errors_m();
    for (size_t p = 0; p < points.size(); ++p) {
      errors.push_back({points[p].weight, point_errors[p]});
    }
    const std::array<metrics::StageTime, 4> stages = {
        metrics::StageTime{"skinning", 1e3 * r.times.skinning_s},
        metrics::StageTime{"broad_phase", 1e3 * r.times.broad_phase_s},
        metrics::StageTime{"narrow_phase", 1e3 * r.times.narrow_phase_s},
        metrics::StageTime{"ik", 1e3 * r.times.ik_s}};
    metrics::FrameFigures figures;
    figures.interaction = errors;
    figures.target_penetration_m = skin.target_penetration.max_depth_m();
    figures.source_penetration_m = skin.source_penetration.max_depth_m();
    figures.contacts = skin.contacts;
    figures.solver_iterations = r.ik.iterations;
    figures.solver_converged =
        request.session.method == RetargetMethod::kNaive || r.ik.converged;
    figures.stages = stages;
    // The frame's own time, without the measuring above: the service runs the same work.
    figures.frame_ms = frame_ms - 1e3 * r.times.measure_s;
    for (int i = 0; i < 2; ++i) {
      figures.target_joints[i] = &(*session)->posed_target(i).joints;
      figures.source_joints[i] = &(*session)->posed_source(i).joints;
    }
    report.AddFrame(figures);
    ++used;
    if (progress && (used % 100 == 0)) say(absl::StrFormat("frame %d of %d", f + 1, frames));
  }

  BatchResult result;
  std::error_code ec;
  std::filesystem::create_directories(request.out_dir, ec);
  if (ec) return absl::UnavailableError(absl::StrCat("cannot create ", request.out_dir));
  for (int i = 0; i < 2; ++i) {
    std::string stem = request.targets[i];
    if (request.targets[0] == request.targets[1]) stem += i == 0 ? "_a" : "_b";
    result.output_bvh[i] = (std::filesystem::path(request.out_dir) / (stem + ".bvh")).string();
    const BvhClip clip =
        MakeCanonicalClip(targets[i].model->body.skeleton, out_poses[i], frame_time_s);
    if (absl::Status s = WriteBvhFile(clip, result.output_bvh[i]); !s.ok()) return s;
  }

  result.report = report.ToJson();
  result.report["method"] = RetargetMethodName(request.session.method);
  result.report["sources"] = {request.source_bvh[0], request.source_bvh[1]};
  result.report["source_characters"] = {source_characters[0].model->body.name,
                                        source_characters[1].model->body.name};
  result.report["targets"] = {request.targets[0], request.targets[1]};
  result.report["source_character_fallbacks"] = fallbacks;
  result.report["source_scale_m_per_unit"] = *scale;
  result.report["source_scale_rule"] = scale_rule;
  result.report["frame_time_s"] = frame_time_s;
  result.report["query_spacing_m"] = {{"body", request.collision.query_spacing_m},
                                      {"hands", request.collision.hand_query_spacing_m}};
  return result;
}

}  // namespace aura
