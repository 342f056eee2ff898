#include "core/retarget/retarget_session.h"

#include <chrono>

#include "absl/strings/str_cat.h"
#include "core/geometry/tetrahedron.h"
#include "core/ik/pose_blend.h"
#include "core/skinning/linear_blend.h"

namespace aura {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

ik::IkCharacter IkCharacterOf(const CharacterModel& m) {
  return ik::IkCharacter{m.body.skeleton, m.body.skin.V, m.body.weights,
                         m.aura.V,        m.aura.T,      m.aura.weights};
}

}  // namespace

absl::StatusOr<std::unique_ptr<RetargetSession>> RetargetSession::Create(
    std::array<RuntimeCharacter, 2> sources, std::array<RuntimeCharacter, 2> targets,
    const SessionOptions& options) {
  if (absl::Status s = options.Validate(); !s.ok()) {
    return absl::InvalidArgumentError(absl::StrCat("session options: ", s.message()));
  }
  for (int i = 0; i < 2; ++i) {
    for (const auto& [what, c] : {std::pair{"source", &sources[i]}, {"target", &targets[i]}}) {
      if (!c->model || !c->collision) {
        return absl::InvalidArgumentError(absl::StrCat(what, "[", i, "]: no character"));
      }
    }
    // Interaction points name (tet, barycentric) in the partner's aura and skin vertices by
    // index, so a source and its target must share the aura topology.
    const CharacterModel& s = *sources[i].model;
    const CharacterModel& t = *targets[i].model;
    if (s.aura.T.rows() != t.aura.T.rows() || s.aura.num_skin_vertices != t.aura.num_skin_vertices ||
        s.aura.NumVertices() != t.aura.NumVertices()) {
      return absl::FailedPreconditionError(absl::StrCat(
          "target[", i, "] ", t.body.name, " (family ", t.family, ") does not share the aura "
          "topology of source[", i, "] ", s.body.name, " (family ", s.family, ")"));
    }
  }
  if (sources[0].model->aura.T.rows() != sources[1].model->aura.T.rows()) {
    return absl::FailedPreconditionError(
        "the two sources come from different character families; all four characters must "
        "share one aura topology");
  }
  return std::unique_ptr<RetargetSession>(
      new RetargetSession(std::move(sources), std::move(targets), options));
}

RetargetSession::RetargetSession(std::array<RuntimeCharacter, 2> sources,
                                 std::array<RuntimeCharacter, 2> targets,
                                 const SessionOptions& options)
    : sources_(std::move(sources)),
      targets_(std::move(targets)),
      options_(options),
      collision_(options.max_interaction_points, options.temporal_coherence,
                 options.interaction_falloff),
      contact_detectors_{
          FootContactDetector(sources_[0].model->body.skeleton, options.foot_contact),
          FootContactDetector(sources_[1].model->body.skeleton, options.foot_contact)} {
  const ik::IkOptions ik_options = options_.IkSolverOptions();
  for (int i = 0; i < 2; ++i) {
    posed_sources_[i] = std::make_unique<PosedCharacter>(sources_[i].collision);
    // The sources' skins are the ones located in the partner's aura.
    collision_.query_vertices[i] =
        QueryVerticesFor(*sources_[i].model, *sources_[i].collision, options_.query_spacing);
    posed_targets_[i] = std::make_unique<PosedCharacter>(targets_[i].collision);
    const Skeleton& s = sources_[i].model->body.skeleton;
    const Skeleton& t = targets_[i].model->body.skeleton;
    source_directions_[i] = ik::MakeDirectionSet(s, ik_options.directions);
    // Paper eq. (12): the desired root is the source's, raised or lowered by the difference of
    // the rest root heights.
    root_height_offset_m_[i] = t.rest_positions(kPelvis, 1) - s.rest_positions(kPelvis, 1);
    naive_scale_[i] = t.rest_positions(kPelvis, 1) / s.rest_positions(kPelvis, 1);
  }
  if (options_.method != RetargetMethod::kNaive) {
    ik_ = std::make_unique<ik::TwoCharacterIk>(IkCharacterOf(*targets_[0].model),
                                               IkCharacterOf(*targets_[1].model), ik_options);
  }
  // Each guard round appends at most guard_max_per_target constraints per target.
  int guard_constraints = 0;
  if (options_.method == RetargetMethod::kAura && options_.guard_rounds > 0) {
    guard_ = std::make_unique<PenetrationGuard>(targets_, options_);
    guard_constraints = 2 * options_.guard_max_per_target * options_.guard_rounds;
  }
  points_.reserve(options_.max_interaction_points);
  constraints_.reserve(options_.max_interaction_points + guard_constraints);
  point_errors_m_.reserve(options_.max_interaction_points);
}

void RetargetSession::Reset() {
  has_previous_ = false;
  collision_.Reset();
  for (auto& d : contact_detectors_) d.Reset();
  for (auto& locked : foot_locked_) locked.fill(false);
}

void RetargetSession::NaivePose(int i, const Pose& source, Pose* out) const {
  out->local_rotations = source.local_rotations;
  out->root_position = source.root_position * naive_scale_[i];
}

void RetargetSession::BuildTargets(const std::array<Pose, 2>& source_poses) {
  for (int i = 0; i < 2; ++i) {
    ik::CharacterTargets& t = ik_targets_[i];
    const PosedCharacter& src = *posed_sources_[i];
    t.root_position = source_poses[i].root_position + Eigen::Vector3d(0, root_height_offset_m_[i], 0);
    ik::ComputeDirections(source_directions_[i], src.joints, &t.directions);
    t.joint_angles = source_poses[i];
    result_.foot_contact[i] =
        contact_detectors_[i].Update(src.joints, options_.frame_time_s);

    // Eg (eq. 13): while the source foot is planted, the target foot is held where it was
    // when the contact began (on the ground at its own rest height), so it does not skate.
    const Skeleton& target_skeleton = targets_[i].model->body.skeleton;
    ForwardKinematics(target_skeleton, solution_[i], &scratch_joints_);
    t.num_positions = 0;
    for (size_t f = 0; f < kFootJoints.size(); ++f) {
      const int joint = kFootJoints[f];
      if (!result_.foot_contact[i][f]) {
        foot_locked_[i][f] = false;
        continue;
      }
      if (!foot_locked_[i][f]) {
        foot_locked_[i][f] = true;
        foot_lock_position_[i][f] = scratch_joints_.world_position[joint];
        foot_lock_position_[i][f].y() = target_skeleton.rest_positions(joint, 1);
      }
      t.positions[t.num_positions++] = ik::PositionTarget{joint, foot_lock_position_[i][f], 1.0};
    }
  }
}

const FrameResult& RetargetSession::Process(const std::array<Pose, 2>& source_poses) {
  const auto start = Clock::now();
  result_.times = StageTimes{};
  // The joints only: FindInteractionPoints skins the aura parts and skin vertices it reads.
  for (int i = 0; i < 2; ++i) {
    PoseJoints(*sources_[i].model, source_poses[i], posed_sources_[i].get());
  }
  const double joints_s = SecondsSince(start);
  FindInteractionPoints(*sources_[0].model, posed_sources_[0].get(), *sources_[1].model,
                        posed_sources_[1].get(), &collision_, &points_);
  result_.times.skinning_s = joints_s + collision_.stats.lazy_pose_s;
  result_.times.broad_phase_s = collision_.stats.broad_phase_s;
  result_.times.narrow_phase_s = collision_.stats.narrow_phase_s + collision_.stats.output_s;
  result_.interaction_points = static_cast<int>(points_.size());
  result_.dropped_points = collision_.stats.dropped_points;

  const auto ik_start = Clock::now();
  if (!has_previous_) {
    for (int i = 0; i < 2; ++i) NaivePose(i, source_poses[i], &solution_[i]);
  }
  if (options_.method == RetargetMethod::kNaive) {
    for (int i = 0; i < 2; ++i) {
      NaivePose(i, source_poses[i], &solution_[i]);
      contact_detectors_[i].Update(posed_sources_[i]->joints, options_.frame_time_s);
      result_.foot_contact[i] = contact_detectors_[i].contacts();
    }
    result_.ik = ik::IkSummary{};
    result_.target = solution_;
  } else {
    BuildTargets(source_poses);
    constraints_.clear();
    if (options_.method == RetargetMethod::kAura) {
      // An evenly spaced subset when there are too many (session_options.h): points come
      // grouped by direction and vertex, so a stride keeps every region represented.
      const int n = static_cast<int>(points_.size());
      const int cap = options_.max_ik_constraints;
      const int stride = cap > 0 && n > cap ? (n + cap - 1) / cap : 1;
      const double scale = static_cast<double>(stride);
      for (int i = 0; i < n; i += stride) {
        const InteractionPoint& p = points_[i];
        constraints_.push_back(ik::InteractionConstraint{p.skin_character, p.skin_vertex,
                                                         p.aura_tet, p.barycentric,
                                                         p.weight * scale});
      }
    }
    if (!options_.solve_fingers) {
      // Frozen fingers keep their warm-start rotation in the solve: make that the source's.
      for (int i = 0; i < 2; ++i) {
        for (int j = kLeftIndex1; j < kNumJoints; ++j) {
          solution_[i].local_rotations[j] = source_poses[i].local_rotations[j];
        }
      }
    }
    result_.ik = ik_->Solve(constraints_, ik_targets_, &solution_,
                            has_previous_ ? &previous_ : nullptr);
    // Contacts the solve pushed through the partner (session_options.h).
    result_.penetrating_constraints = 0;
    for (int round = 0; round < options_.penetration_rounds && options_.penetration_reweight > 1 &&
                        !constraints_.empty();
         ++round) {
      const int inside = ReweightPenetratingConstraints();
      if (round == 0) result_.penetrating_constraints = inside;
      if (inside == 0) break;
      SolveAgain();
    }
    result_.guarded_vertices = 0;
    if (guard_) GuardPenetration();
    if (has_previous_ && options_.temporal_blend < 1) {
      for (int i = 0; i < 2; ++i) {
        ik::BlendPoses(previous_[i], solution_[i], options_.temporal_blend, &solution_[i]);
      }
    }
    result_.target = solution_;
  }
  result_.times.ik_s = SecondsSince(ik_start);
  previous_ = solution_;
  has_previous_ = true;

  if (options_.measure_interaction_error) {
    const auto measure_start = Clock::now();
    MeasureInteractionError();
    result_.times.measure_s = SecondsSince(measure_start);
  }
  result_.times.total_s = SecondsSince(start);
  return result_;
}

void RetargetSession::SkinSolution() {
  for (int i = 0; i < 2; ++i) {
    const Skeleton& skeleton = targets_[i].model->body.skeleton;
    ForwardKinematics(skeleton, solution_[i], &scratch_joints_);
    ComputeSkinningTransforms(skeleton, scratch_joints_, &target_skinning_[i]);
  }
}

double RetargetSession::MeanConstraintWeight() const {
  double sum = 0;
  for (const ik::InteractionConstraint& c : constraints_) sum += c.weight;
  return sum / static_cast<double>(constraints_.size());
}

void RetargetSession::SolveAgain() {
  const ik::IkSummary again =
      ik_->Solve(constraints_, ik_targets_, &solution_, has_previous_ ? &previous_ : nullptr);
  result_.ik.iterations += again.iterations;
  result_.ik.accepted_steps += again.accepted_steps;
  result_.ik.final_cost = again.final_cost;
  result_.ik.final_energies = again.final_energies;
  result_.ik.termination = again.termination;
  result_.ik.converged = again.converged;
}

void RetargetSession::GuardPenetration() {
  // The guard's weight follows the frame's Es weights (eq. 10 normalises them per part, so
  // their scale depends on how many points there are); a frame without points has none to
  // follow and uses that of one point in a part of 64.
  const double weight =
      options_.guard_weight * (constraints_.empty() ? 1.0 / 64 : MeanConstraintWeight());
  for (int round = 0; round < options_.guard_rounds; ++round) {
    SkinSolution();
    const int found = guard_->Find(target_skinning_, weight, &constraints_);
    result_.guarded_vertices += found;
    if (found == 0) break;
    SolveAgain();
  }
}

int RetargetSession::ReweightPenetratingConstraints() {
  SkinSolution();
  // Paper eq. (1) for one aura row of target i (skin rows are the skin).
  const auto skinned = [&](int i, int v) {
    const AuraMesh& aura = targets_[i].model->aura;
    return SkinVertex(aura.weights, target_skinning_[i], aura.V, v);
  };
  // A contact arriving from far (S near 1, eq. 10) weighs almost nothing, so a penetrating
  // constraint is raised to at least the mean weight before the factor.
  const double mean_weight = MeanConstraintWeight();
  int inside = 0;
  for (ik::InteractionConstraint& c : constraints_) {
    const int partner = 1 - c.character;
    const AuraMesh& aura = targets_[partner].model->aura;
    std::array<Eigen::Vector3d, 4> y;
    for (int k = 0; k < 4; ++k) y[k] = skinned(partner, aura.T(c.partner_tet, k));
    const Eigen::Vector4d b = Barycentric(skinned(c.character, c.skin_vertex), y[0], y[1], y[2], y[3]);
    // The aura's rest distance to the skin is linear over the tet: below zero is inside.
    double sd = 0;
    for (int k = 0; k < 4; ++k) sd += b[k] * aura.rest_signed_distance[aura.T(c.partner_tet, k)];
    if (sd < -options_.penetration_tolerance_m) {
      c.weight = std::max(c.weight, mean_weight) * options_.penetration_reweight;
      ++inside;
    }
  }
  return inside;
}

void RetargetSession::PoseWholeSources() {
  for (int i = 0; i < 2; ++i) PoseRemainder(*sources_[i].model, posed_sources_[i].get());
}

void RetargetSession::MeasureInteractionError() {
  for (int i = 0; i < 2; ++i) {
    PoseCharacter(*targets_[i].model, solution_[i], posed_targets_[i].get());
  }
  point_errors_m_.clear();
  for (const InteractionPoint& p : points_) {
    const int owner = p.skin_character;
    const int partner = 1 - owner;
    const Eigen::Vector3d target_point =
        TargetInteractionPoint(*posed_targets_[partner], targets_[partner].model->aura, p);
    point_errors_m_.push_back((target_point - posed_targets_[owner]->SkinVertex(p.skin_vertex)).norm());
  }
}

}  // namespace aura
