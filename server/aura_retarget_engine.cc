#include "server/aura_retarget_engine.h"

#include <chrono>
#include <mutex>
#include <optional>

#include "absl/strings/str_cat.h"
#include "core/body/body_model.h"
#include "core/body/body_shape.h"
#include "core/character/character_builder.h"
#include "core/motion/capture_layouts.h"
#include "core/motion/joint_position_fit.h"
#include "core/motion/skeleton_from_positions.h"
#include "core/retarget/retarget_session.h"

namespace aura::server {

class SourceBodyFactory {
 public:
  explicit SourceBodyFactory(std::shared_ptr<const CharacterRegistry> registry)
      : registry_(std::move(registry)) {}

  // A character whose rest skeleton is `skeleton`, in the family of `like`.
  absl::StatusOr<CharacterModelPtr> Build(const Skeleton& skeleton, const CharacterModel& like,
                                          const std::string& name) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!body_model_) body_model_.emplace(BodyModel::Build());
    if (!family_ || family_->family != like.family) {
      CharacterModelPtr tmpl;
      for (const auto& [n, m] : registry_->characters()) {
        if (m->family == like.family && n.rfind("template_", 0) == 0) tmpl = m;
      }
      if (!tmpl) {
        return absl::FailedPreconditionError(absl::StrCat(
            "sources.skeleton: no template character of family '", like.family,
            "' on this server, so no body can be fitted to a described skeleton; name a "
            "source character instead"));
      }
      absl::StatusOr<std::shared_ptr<const FamilyTemplate>> family = FamilyTemplateFromModel(*tmpl);
      if (!family.ok()) return family.status();
      family_ = *std::move(family);
    }
    Body body = body_model_->MakeBodyForSkeleton(skeleton, BuiltInCast().front());
    body.name = name;
    absl::StatusOr<CharacterModel> model = BuildCharacterModel(*family_, std::move(body));
    if (!model.ok()) return model.status();
    return std::make_shared<const CharacterModel>(*std::move(model));
  }

  const CharacterRegistry& registry() const { return *registry_; }

 private:
  std::shared_ptr<const CharacterRegistry> registry_;
  std::mutex mutex_;
  std::optional<BodyModel> body_model_;
  std::shared_ptr<const FamilyTemplate> family_;
};

namespace {

const PositionLayout* LayoutOf(JointLayout layout) {
  switch (layout) {
    case JointLayout::kKinectV2_25:
      return &KinectV2Layout();
    case JointLayout::kAzureKinect32:
      return &AzureKinectLayout();
    case JointLayout::kCanonical52:
      return nullptr;
  }
  return nullptr;
}

// The rest skeleton a SourceSkeletonSpec describes, on the canonical joints.
absl::StatusOr<Skeleton> SkeletonOf(const SourceSkeletonSpec& spec,
                                    const Skeleton& template_skeleton, int person) {
  const std::string field = absl::StrCat("sources[", person, "].skeleton");
  if (spec.bone_lengths) return WithBoneLengths(template_skeleton, *spec.bone_lengths);
  if (spec.layout == JointLayout::kCanonical52) {
    if (spec.rest_positions.size() != static_cast<size_t>(kNumJoints)) {
      return absl::InvalidArgumentError(absl::StrCat(
          field, ".rest_positions: ", spec.rest_positions.size(), " joints, expected 52"));
    }
    Skeleton s;
    for (int j = 0; j < kNumJoints; ++j)
      s.rest_positions.row(j) = spec.rest_positions[j].transpose();
    return s;
  }
  const PositionLayout& layout = *LayoutOf(spec.layout);
  JointPositionFrame frame(static_cast<Eigen::Index>(spec.rest_positions.size()), 3);
  for (size_t i = 0; i < spec.rest_positions.size(); ++i)
    frame.row(i) = spec.rest_positions[i].transpose();
  std::array<JointPositionFrame, 1> frames = {frame};
  absl::StatusOr<Skeleton> s = EstimateSkeletonFromPositions(layout, template_skeleton, frames, 1);
  if (!s.ok()) return absl::InvalidArgumentError(absl::StrCat(field, ": ", s.status().message()));
  return s;
}

class AuraEngine : public RetargetSessionEngine {
 public:
  explicit AuraEngine(std::shared_ptr<SourceBodyFactory> bodies) : bodies_(std::move(bodies)) {}

  absl::Status Open(const SessionConfig& config) override {
    std::array<RuntimeCharacter, 2> sources, targets;
    for (int i = 0; i < 2; ++i) {
      targets[i] = MakeRuntimeCharacter(config.targets[i]);
      const SourceActorSpec& spec = config.sources[i];
      CharacterModelPtr source = spec.character;
      if (!source) {
        if (!spec.skeleton) {
          return absl::InvalidArgumentError(
              absl::StrCat("sources[", i, "]: no character or skeleton"));
        }
        absl::StatusOr<Skeleton> skeleton =
            SkeletonOf(*spec.skeleton, config.targets[i]->body.skeleton, i);
        if (!skeleton.ok()) return skeleton.status();
        absl::StatusOr<CharacterModelPtr> built =
            bodies_->Build(*skeleton, *config.targets[i], absl::StrCat("source_", i));
        if (!built.ok()) return built.status();
        source = *built;
      }
      sources[i] = MakeRuntimeCharacter(source);
    }
    absl::StatusOr<std::unique_ptr<RetargetSession>> session =
        RetargetSession::Create(sources, targets, config.options);
    if (!session.ok()) return session.status();
    session_ = *std::move(session);
    return absl::OkStatus();
  }

  FrameOutcome Process(const SourceFrame& frame, std::stop_token stop, FrameResult* out) override {
    if (stop.stop_requested()) return FrameOutcome::kCancelled;
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < 2; ++i) {
      const SourcePoseInput& in = frame.sources[i];
      if (in.kind == SourcePoseInput::Kind::kRotations) {
        poses_[i] = in.pose;
        continue;
      }
      if (!FitPositions(i, in)) return FrameOutcome::kFailed;
    }
    const aura::FrameResult& r = session_->Process(poses_);
    out->targets = r.target;
    out->diagnostics.interaction_points = r.interaction_points;
    out->diagnostics.energy = r.ik.final_cost;
    out->diagnostics.iterations = r.ik.iterations;
    out->diagnostics.guarded_vertices = r.guarded_vertices;
    out->diagnostics.solve_time_us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
    return FrameOutcome::kOk;
  }

 private:
  // Capture-rig positions to a pose on the source character's skeleton (warm-started IK).
  bool FitPositions(int i, const SourcePoseInput& in) {
    const PositionLayout* layout = LayoutOf(in.layout);
    if (!layout) return false;
    if (!fitters_[i]) {
      absl::StatusOr<JointPositionFitter> fitter = JointPositionFitter::Create(
          *layout, session_->source(i).model->body.skeleton, PositionFitOptions{});
      if (!fitter.ok()) return false;
      fitters_[i].emplace(*std::move(fitter));
      positions_[i].resize(in.num_positions, 3);
    }
    for (int k = 0; k < in.num_positions; ++k) positions_[i].row(k) = in.positions[k].transpose();
    fitters_[i]->Fit(positions_[i], &poses_[i]);
    return true;
  }

  std::shared_ptr<SourceBodyFactory> bodies_;
  std::unique_ptr<RetargetSession> session_;
  std::array<Pose, 2> poses_;
  std::array<std::optional<JointPositionFitter>, 2> fitters_;
  std::array<JointPositionFrame, 2> positions_;
};

}  // namespace

EngineFactory AuraEngineFactory(std::shared_ptr<const CharacterRegistry> registry) {
  auto bodies = std::make_shared<SourceBodyFactory>(std::move(registry));
  return [bodies]() -> absl::StatusOr<std::unique_ptr<RetargetSessionEngine>> {
    return std::unique_ptr<RetargetSessionEngine>(new AuraEngine(bodies));
  };
}

}  // namespace aura::server
