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
#include "core/motion/bvh_joint_mapping.h"
#include "core/motion/canonical_clip.h"
#include "core/motion/joint_position_fit.h"
#include "core/motion/position_clip.h"
#include "core/motion/skeleton_from_bvh.h"
#include "core/motion/skeleton_from_positions.h"
#include "core/retarget/retarget_session.h"

namespace aura {
namespace {

constexpr double kAssumedStature_m = 1.70;

// Frames of a joint-position clip whose segment lengths make the actor's skeleton.
constexpr int kSkeletonFrames = 60;

// One actor's input: a BVH clip mapped onto the canonical joints, or a capture rig's joint
// positions (position_clip.h), told apart by the file name (.csv: positions).
struct SourceInput {
  std::string path;
  BvhClip clip;
  BvhJointMapping map;
  std::optional<PositionClip> positions;

  bool is_positions() const { return positions.has_value(); }
  const std::vector<std::string>& warnings() const {
    return positions ? positions->warnings : clip.warnings;
  }
};

bool IsPositionFile(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  return ext == ".csv" || ext == ".CSV";
}

absl::StatusOr<SourceInput> ReadSource(const std::string& path) {
  SourceInput source;
  source.path = path;
  if (IsPositionFile(path)) {
    absl::StatusOr<PositionClip> positions = ReadPositionCsv(path);
    if (!positions.ok()) return positions.status();
    source.positions = *std::move(positions);
    return source;
  }
  absl::StatusOr<BvhClip> clip = ReadBvhFile(path);
  if (!clip.ok()) return clip.status();
  absl::StatusOr<BvhJointMapping> map = AutoMapBvhJoints(*clip);
  if (!map.ok()) {
    return absl::Status(map.status().code(), absl::StrCat(path, ": ", map.status().message()));
  }
  source.clip = *std::move(clip);
  source.map = *std::move(map);
  return source;
}

// The actor's skeleton on the family's rest directions: bone lengths from the BVH skeleton,
// or measured between the rig's joints over the first frames.
absl::StatusOr<Skeleton> ActorSkeleton(const SourceInput& source, double scale,
                                       const Skeleton& family_skeleton) {
  if (source.positions) {
    absl::StatusOr<Skeleton> s = EstimateSkeletonFromPositions(
        *source.positions->layout, family_skeleton, source.positions->frames, kSkeletonFrames);
    if (!s.ok()) {
      return absl::Status(s.status().code(), absl::StrCat(source.path, ": ", s.status().message()));
    }
    return s;
  }
  absl::StatusOr<Skeleton> actor =
      EstimateSkeletonFromBvh(source.clip, source.map, scale, family_skeleton);
  if (!actor.ok()) return actor.status();
  // A body posed like the capture's rest (a T-pose, say) would be too far from the template
  // for its aura to follow.
  return WithBoneLengths(family_skeleton, actor->BoneLengths());
}

// The actor's motion on `skeleton` (the source character's): bone directions of the BVH clip,
// or the skeleton fitted to the rig's positions frame by frame (warm-started IK).
absl::StatusOr<RetargetedMotion> SourceMotion(const SourceInput& source, const Skeleton& skeleton,
                                              const RetargetOptions& options) {
  if (!source.positions) return RetargetClip(source.clip, source.map, skeleton, options);
  absl::StatusOr<JointPositionFitter> fitter =
      JointPositionFitter::Create(*source.positions->layout, skeleton, PositionFitOptions{});
  if (!fitter.ok()) return fitter.status();
  RetargetedMotion motion;
  motion.frame_time_s = source.positions->frame_time_s;
  Pose pose = Pose::Rest(skeleton);
  for (const JointPositionFrame& frame : source.positions->frames) {
    fitter->Fit(frame, &pose);
    motion.poses.push_back(pose);
  }
  return motion;
}

// A body fitted to the actor's bone lengths, with the average man's girth, built into the
// template's family so that it shares the targets' aura topology.
absl::StatusOr<CharacterModelPtr> FitSourceCharacter(const Skeleton& actor,
                                                     const BodyModel& body_model,
                                                     const FamilyTemplate& family,
                                                     const std::string& name) {
  const std::vector<BodyShape> cast = BuiltInCast();
  Body body = body_model.MakeBodyForSkeleton(actor, cast.front());
  body.name = name;
  absl::StatusOr<CharacterModel> model = BuildCharacterModel(family, std::move(body));
  if (!model.ok()) return model.status();
  return std::make_shared<const CharacterModel>(*std::move(model));
}

// Metres per unit of joint-position files: given, or from a stated stature, or metres, checked
// against a human stature so that millimetre files (Azure Kinect) do not pass silently.
absl::StatusOr<double> PositionScale(std::array<SourceInput, 2>& sources,
                                     const BatchRequest& request, const Skeleton& family_skeleton,
                                     std::string* rule) {
  auto stature = [&](const SourceInput& s) -> absl::StatusOr<double> {
    absl::StatusOr<Skeleton> actor = ActorSkeleton(s, 1, family_skeleton);
    if (!actor.ok()) return actor.status();
    return actor->HeadJointHeight() / kHeadJointStatureFraction;
  };
  double scale = 1;
  if (request.source_scale > 0) {
    scale = request.source_scale;
    *rule = "given (--source-scale)";
  } else if (request.source_height_m > 0) {
    absl::StatusOr<double> h = stature(sources[0]);
    if (!h.ok()) return h.status();
    scale = request.source_height_m / *h;
    *rule = absl::StrFormat("from a stated stature of %.3f m (--source-height)", request.source_height_m);
  } else {
    *rule = "1 (joint-position files are in metres unless --source-scale says otherwise)";
  }
  if (scale != 1)
    for (SourceInput& s : sources)
      for (JointPositionFrame& f : s.positions->frames) f *= scale;
  for (const SourceInput& s : sources) {
    absl::StatusOr<double> h = stature(s);
    if (!h.ok()) return h.status();
    if (*h < 0.8 || *h > 2.5)
      return absl::InvalidArgumentError(absl::StrFormat(
          "%s: at %g m per unit the actor would be %.3g m tall; give --source-scale (0.001 for "
          "millimetres) or --source-height", s.path, scale, *h));
  }
  return scale;
}

void Say(const BatchProgressFn& progress, std::string_view message) {
  if (progress) progress(message);
}

// Both actors' inputs, which must be of one kind.
absl::StatusOr<std::array<SourceInput, 2>> ReadSources(const BatchRequest& request,
                                                       const BatchProgressFn& progress) {
  std::array<SourceInput, 2> sources;
  for (int i = 0; i < 2; ++i) {
    absl::StatusOr<SourceInput> s = ReadSource(request.sources[i]);
    if (!s.ok()) return s.status();
    sources[i] = *std::move(s);
    for (const std::string& w : sources[i].warnings()) Say(progress, request.sources[i] + ": " + w);
  }
  if (sources[0].is_positions() != sources[1].is_positions()) {
    return absl::InvalidArgumentError(
        "the two sources must both be BVH files or both joint-position files (.csv)");
  }
  return sources;
}

struct ScaleChoice {
  double m_per_unit = 1;
  std::string rule;  // how it was chosen, for the report
};

// One scale for both actors, since they share one world frame: given, from a stated stature,
// or by the rule of the file kind (BatchRequest::source_scale).
absl::StatusOr<ScaleChoice> ChooseScale(std::array<SourceInput, 2>& sources,
                                        const BatchRequest& request,
                                        const Skeleton& family_skeleton) {
  ScaleChoice out;
  absl::StatusOr<double> scale = 1.0;
  if (sources[0].is_positions()) {
    scale = PositionScale(sources, request, family_skeleton, &out.rule);
  } else {
    RetargetOptions motion_options;
    if (request.source_scale > 0) {
      motion_options.source_scale = request.source_scale;
      out.rule = "given (--source-scale)";
    } else if (request.source_height_m > 0) {
      motion_options.source_height_m = request.source_height_m;
      out.rule = absl::StrFormat("from a stated stature of %.3f m (--source-height)",
                                 request.source_height_m);
    } else if (sources[0].map.map_name == "canonical") {
      motion_options.source_scale = 1.0;
      out.rule = "1 (canonical clip, metres)";
    } else {
      motion_options.source_height_m = kAssumedStature_m;
      out.rule = absl::StrFormat(
          "assumed: a %.2f m stature (give --source-scale or --source-height)", kAssumedStature_m);
    }
    scale = SourceScale(sources[0].clip, sources[0].map, motion_options);
  }
  if (!scale.ok()) return scale.status();
  out.m_per_unit = *scale;
  return out;
}

// The member of `family` (no template) closest in stature to `height_m`, or null.
CharacterModelPtr ClosestMember(const AssetDirectory& assets, const std::string& family,
                                double height_m) {
  CharacterModelPtr best;
  for (const auto& [name, model] : assets.characters) {
    if (model->family != family || name.rfind("template_", 0) == 0) continue;
    if (!best || std::abs(model->body.skeleton.HeadJointHeight() - height_m) <
                     std::abs(best->body.skeleton.HeadJointHeight() - height_m)) {
      best = model;
    }
  }
  return best;
}

struct SourceCharacters {
  std::array<RuntimeCharacter, 2> characters;
  std::vector<std::string> fallbacks;  // "A: name" per actor no body could be fitted to
};

// Source characters: named, or fitted to each actor's skeleton in the family of
// `family_template`.
absl::StatusOr<SourceCharacters> ChooseSourceCharacters(const BatchRequest& request,
                                                        const AssetDirectory& assets,
                                                        const CharacterModel& family_template,
                                                        const std::array<SourceInput, 2>& sources,
                                                        double scale,
                                                        const BatchProgressFn& progress) {
  SourceCharacters out;
  std::optional<BodyModel> body_model;
  std::shared_ptr<const FamilyTemplate> family;
  for (int i = 0; i < 2; ++i) {
    if (!request.source_characters[i].empty()) {
      absl::StatusOr<CharacterModelPtr> s = assets.Find(request.source_characters[i]);
      if (!s.ok()) return s.status();
      out.characters[i] = MakeRuntimeCharacter(*s);
      continue;
    }
    if (!family) {
      Say(progress,
          "fitting source bodies to the actors' skeletons (family " + family_template.family + ")");
      body_model.emplace(BodyModel::Build());
      absl::StatusOr<std::shared_ptr<const FamilyTemplate>> f =
          FamilyTemplateFromModel(family_template);
      if (!f.ok()) return f.status();
      family = *std::move(f);
    }
    absl::StatusOr<Skeleton> actor =
        ActorSkeleton(sources[i], scale, family_template.body.skeleton);
    if (!actor.ok()) return actor.status();
    absl::StatusOr<CharacterModelPtr> s =
        FitSourceCharacter(*actor, *body_model, *family, i == 0 ? "source_a" : "source_b");
    if (!s.ok()) {
      // Some captures have proportions no body of the family can take on (the aura fit would
      // invert tets): use the family member closest in stature instead, and say so.
      const CharacterModelPtr best =
          ClosestMember(assets, family->family, actor->HeadJointHeight());
      if (!best) return s.status();
      Say(progress, absl::StrCat("actor ", i == 0 ? "A" : "B", ": no body fits its skeleton (",
                                 s.status().message(), "); using ", best->body.name, " instead"));
      out.fallbacks.push_back(absl::StrCat(i == 0 ? "A" : "B", ": ", best->body.name));
      s = best;
    }
    out.characters[i] = MakeRuntimeCharacter(*s);
  }
  return out;
}

// Both actors' motion on their source characters' skeletons.
absl::StatusOr<std::array<RetargetedMotion, 2>> SourceMotions(
    const std::array<SourceInput, 2>& sources, const std::array<RuntimeCharacter, 2>& characters,
    double scale) {
  std::array<RetargetedMotion, 2> motion;
  for (int i = 0; i < 2; ++i) {
    absl::StatusOr<RetargetedMotion> m = SourceMotion(
        sources[i], characters[i].model->body.skeleton, RetargetOptions{scale, 0, false});
    if (!m.ok()) return m.status();
    motion[i] = *std::move(m);
  }
  return motion;
}

// What a frame's figures point into (metrics::FrameFigures holds spans), reused across frames.
struct FrameScratch {
  std::array<Vertices, 4> skins;  // sources A, B, targets A, B
  std::vector<metrics::WeightedError> errors;
  std::array<metrics::StageTime, 4> stages;
};

// One frame's figures for the report, after session.Process and PoseWholeSources; valid
// until the next call with the same scratch.
metrics::FrameFigures MeasureFrame(const RetargetSession& session, const FrameResult& r,
                                   metrics::SkinMeter& meter, double frame_ms,
                                   FrameScratch* scratch) {
  std::array<Vertices, 4>& skins = scratch->skins;
  for (int i = 0; i < 2; ++i) {
    skins[i] = session.posed_source(i).skin_world();
    skins[2 + i] = session.posed_target(i).skin_world();
  }
  const metrics::SkinFrameFigures skin = meter.Measure(skins[0], skins[1], skins[2], skins[3]);
  scratch->errors.clear();
  const auto points = session.points();
  const auto point_errors = session.point_errors_m();
  for (size_t p = 0; p < points.size(); ++p) {
    scratch->errors.push_back({points[p].weight, point_errors[p]});
  }
  scratch->stages = {metrics::StageTime{"skinning", 1e3 * r.times.skinning_s},
                     metrics::StageTime{"broad_phase", 1e3 * r.times.broad_phase_s},
                     metrics::StageTime{"narrow_phase", 1e3 * r.times.narrow_phase_s},
                     metrics::StageTime{"ik", 1e3 * r.times.ik_s}};
  metrics::FrameFigures figures;
  figures.interaction = scratch->errors;
  figures.target_penetration_m = skin.target_penetration.max_depth_m();
  figures.source_penetration_m = skin.source_penetration.max_depth_m();
  figures.contacts = skin.contacts;
  figures.solver_iterations = r.ik.iterations;
  figures.solver_converged = session.options().method == RetargetMethod::kNaive || r.ik.converged;
  figures.stages = scratch->stages;
  // The frame's own time, without the measuring: the service runs the same work.
  figures.frame_ms = frame_ms - 1e3 * r.times.measure_s;
  for (int i = 0; i < 2; ++i) {
    figures.target_joints[i] = &session.posed_target(i).joints;
    figures.source_joints[i] = &session.posed_source(i).joints;
  }
  return figures;
}

// Runs every frame_step-th of the first `frames` frames (at most max_frames) through the
// session; returns the quality report and appends the target poses to *out_poses.
nlohmann::json RetargetFrames(RetargetSession& session,
                              const std::array<RetargetedMotion, 2>& motion, int frames,
                              const BatchRequest& request,
                              std::array<std::vector<Pose>, 2>* out_poses,
                              const BatchProgressFn& progress) {
  metrics::ReportOptions report_options;
  report_options.frame_rate_hz = 1.0 / session.options().frame_time_s;
  report_options.foot_contact = session.options().foot_contact;
  for (int i = 0; i < 2; ++i) {
    report_options.source_skeletons[i] = session.source(i).model->body.skeleton;
  }
  metrics::RetargetReport report(report_options);
  metrics::SkinMeter meter(session.source(0).model->body.skin, session.source(1).model->body.skin,
                           session.target(0).model->body.skin, session.target(1).model->body.skin);
  FrameScratch scratch;
  int used = 0;
  for (int f = 0; f < frames; f += request.frame_step) {
    if (request.max_frames > 0 && used >= request.max_frames) break;
    const auto frame_start = std::chrono::steady_clock::now();
    const FrameResult& r = session.Process({motion[0].poses[f], motion[1].poses[f]});
    const double frame_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - frame_start)
            .count();
    session.PoseWholeSources();  // the skin meter reads every source vertex
    for (int i = 0; i < 2; ++i) (*out_poses)[i].push_back(r.target[i]);
    report.AddFrame(MeasureFrame(session, r, meter, frame_ms, &scratch));
    ++used;
    if (used % 100 == 0) Say(progress, absl::StrFormat("frame %d of %d", f + 1, frames));
  }
  return report.ToJson();
}

// One BVH per target in out_dir, <target>.bvh (suffixed _a/_b if the names match).
absl::StatusOr<std::array<std::string, 2>> WriteTargetClips(
    const BatchRequest& request, const std::array<RuntimeCharacter, 2>& targets,
    const std::array<std::vector<Pose>, 2>& poses, double frame_time_s) {
  std::error_code ec;
  std::filesystem::create_directories(request.out_dir, ec);
  if (ec) return absl::UnavailableError(absl::StrCat("cannot create ", request.out_dir));
  std::array<std::string, 2> paths;
  for (int i = 0; i < 2; ++i) {
    std::string stem = request.targets[i];
    if (request.targets[0] == request.targets[1]) stem += i == 0 ? "_a" : "_b";
    paths[i] = (std::filesystem::path(request.out_dir) / (stem + ".bvh")).string();
    const BvhClip clip = MakeCanonicalClip(targets[i].model->body.skeleton, poses[i], frame_time_s);
    if (absl::Status s = WriteBvhFile(clip, paths[i]); !s.ok()) return s;
  }
  return paths;
}

// The run's description beside the report's figures: inputs, characters, scale and options.
void DescribeRun(const BatchRequest& request, const SessionOptions& options,
                 const std::array<SourceInput, 2>& sources, const SourceCharacters& characters,
                 const ScaleChoice& scale, nlohmann::json* report) {
  nlohmann::json& r = *report;
  r["method"] = RetargetMethodName(options.method);
  r["sources"] = {request.sources[0], request.sources[1]};
  r["source_characters"] = {characters.characters[0].model->body.name,
                            characters.characters[1].model->body.name};
  r["targets"] = {request.targets[0], request.targets[1]};
  r["source_character_fallbacks"] = characters.fallbacks;
  const bool positions = sources[0].is_positions();
  r["source_format"] = positions ? "joint_positions" : "bvh";
  if (positions) r["source_layout"] = sources[0].positions->layout->name;
  r["source_scale_m_per_unit"] = scale.m_per_unit;
  r["source_scale_rule"] = scale.rule;
  r["frame_time_s"] = options.frame_time_s;
  r["query_spacing_m"] = {{"body", options.query_spacing.body_m},
                          {"hands", options.query_spacing.hand_m}};
  const ik::EnergyWeights& w = options.weights;
  r["energy_weights"] = {
      {"interaction", w.interaction}, {"direction", w.direction},     {"root", w.root},
      {"contact", w.contact},         {"joint_angle", w.joint_angle}, {"smoothness", w.smoothness}};
  r["interaction_falloff"] = InteractionFalloffName(options.interaction_falloff);
  r["guard_rounds"] = options.guard_rounds;
}

}  // namespace

absl::StatusOr<BatchResult> RunBatchRetarget(const BatchRequest& request,
                                             const BatchProgressFn& progress) {
  if (request.frame_step < 1) return absl::InvalidArgumentError("frame_step must be >= 1");
  if (absl::Status s = request.session.Validate(); !s.ok()) return s;
  absl::StatusOr<AssetDirectory> assets = LoadAssetDirectory(request.assets_dir);
  if (!assets.ok()) return assets.status();
  absl::StatusOr<std::array<SourceInput, 2>> sources = ReadSources(request, progress);
  if (!sources.ok()) return sources.status();

  // Targets, and the family every source character must belong to.
  std::array<RuntimeCharacter, 2> targets;
  for (int i = 0; i < 2; ++i) {
    absl::StatusOr<CharacterModelPtr> t = assets->Find(request.targets[i]);
    if (!t.ok()) return t.status();
    targets[i] = MakeRuntimeCharacter(*t);
  }
  absl::StatusOr<CharacterModelPtr> family_template =
      assets->FamilyTemplateOf(targets[0].model->family);
  if (!family_template.ok()) return family_template.status();

  absl::StatusOr<ScaleChoice> scale =
      ChooseScale(*sources, request, (*family_template)->body.skeleton);
  if (!scale.ok()) return scale.status();
  Say(progress,
      absl::StrFormat("source scale %.5f m per file unit, %s", scale->m_per_unit, scale->rule));
  absl::StatusOr<SourceCharacters> source_characters = ChooseSourceCharacters(
      request, *assets, **family_template, *sources, scale->m_per_unit, progress);
  if (!source_characters.ok()) return source_characters.status();
  if ((*sources)[0].is_positions()) {
    Say(progress, "fitting the source characters' skeletons to the joint positions");
  }
  absl::StatusOr<std::array<RetargetedMotion, 2>> motion =
      SourceMotions(*sources, source_characters->characters, scale->m_per_unit);
  if (!motion.ok()) return motion.status();
  const std::array<size_t, 2> lengths = {(*motion)[0].poses.size(), (*motion)[1].poses.size()};
  const int frames = static_cast<int>(std::min(lengths[0], lengths[1]));
  if (lengths[0] != lengths[1]) {
    Say(progress, absl::StrFormat("the clips differ in length (%d and %d frames); using the "
                                  "first %d",
                                  lengths[0], lengths[1], frames));
  }

  SessionOptions options = request.session;
  options.frame_time_s = (*motion)[0].frame_time_s * request.frame_step;
  options.measure_interaction_error = true;
  absl::StatusOr<std::unique_ptr<RetargetSession>> session =
      RetargetSession::Create(source_characters->characters, targets, options);
  if (!session.ok()) return session.status();
  std::array<std::vector<Pose>, 2> out_poses;
  BatchResult result;
  result.report = RetargetFrames(**session, *motion, frames, request, &out_poses, progress);
  absl::StatusOr<std::array<std::string, 2>> written =
      WriteTargetClips(request, targets, out_poses, options.frame_time_s);
  if (!written.ok()) return written.status();
  result.output_bvh = *written;
  DescribeRun(request, options, *sources, *source_characters, *scale, &result.report);
  return result;
}

}  // namespace aura
