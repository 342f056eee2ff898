// One retargeting session: two source characters driven by streamed poses, two target
// characters whose poses are solved per frame (paper sections 5 and 6). The batch program and
// the streaming service both run frames through this.
//
// Per frame: the sources' joints (FK) -> interaction points of each source skin in the
// partner's aura (broad phase on cylinders; LBS of only the aura parts and skin vertices it
// pairs; narrow phase on their refitted tet trees) -> the same (tet, barycentric) points in the
// targets' auras become Es constraints (eqs. 6, 7, 9, 10) -> one Levenberg-Marquardt solve
// over both targets (eq. 8), warm-started from the previous frame (optionally solved again:
// SessionOptions::penetration_reweight, and the penetration guard, penetration_guard.h) ->
// the paper's temporal interpolation.
//
// Model/workspace split: the four characters are shared, immutable models; the session owns
// every buffer, sized at Create, so Process allocates nothing in the steady state.
#pragma once

#include <array>
#include <memory>
#include <span>
#include <vector>

#include "absl/status/statusor.h"
#include "core/collision/interaction_points.h"
#include "core/collision/posed_character.h"
#include "core/ik/two_character_ik.h"
#include "core/retarget/penetration_guard.h"
#include "core/retarget/runtime_character.h"
#include "core/retarget/session_options.h"

namespace aura {

// Wall time of one frame's stages, seconds.
struct StageTimes {
  double skinning_s = 0;      // posing both sources (FK; LBS and tree refit of the parts the
                              // narrow phase reads)
  double broad_phase_s = 0;   // cylinder pairs
  double narrow_phase_s = 0;  // point-in-tet queries and eq. (10) weights
  double ik_s = 0;            // targets, constraints and the LM solve
  double measure_s = 0;       // posing the targets for the interaction error (optional)
  double total_s = 0;
};

struct FrameResult {
  std::array<Pose, 2> target;          // the applied target poses (after interpolation)
  int interaction_points = 0;          // points used this frame (both directions)
  int dropped_points = 0;              // points past max_interaction_points
  int penetrating_constraints = 0;     // reweighted and solved again (penetration_reweight)
  int guarded_vertices = 0;            // penetration guard constraints, all rounds
  ik::IkSummary ik;                    // default-initialised for the naive method
  std::array<std::array<bool, kFootJoints.size()>, 2> foot_contact{};  // per source actor
  StageTimes times;
};

class RetargetSession {
 public:
  // sources[i] is driven by the i-th source pose; targets[i] replaces sources[i]. Sources and
  // targets of one side may be the same character. Errors name the field at fault.
  static absl::StatusOr<std::unique_ptr<RetargetSession>> Create(
      std::array<RuntimeCharacter, 2> sources, std::array<RuntimeCharacter, 2> targets,
      const SessionOptions& options);

  // One frame: the two source poses on the source characters' skeletons (metres, world frame).
  const FrameResult& Process(const std::array<Pose, 2>& source_poses);

  // This frame's interaction points (valid until the next Process).
  std::span<const InteractionPoint> points() const { return points_; }
  // With options.measure_interaction_error: |p_t,i - x_i| per point, metres, aligned with
  // points(); and the posed targets.
  std::span<const double> point_errors_m() const { return point_errors_m_; }
  // The frame path poses only the parts of the sources that the collision reads
  // (posed_character.h); PoseWholeSources poses the rest of this frame's sources, for
  // measurements that need whole skins.
  void PoseWholeSources();
  const PosedCharacter& posed_source(int i) const { return *posed_sources_[i]; }
  const PosedCharacter& posed_target(int i) const { return *posed_targets_[i]; }
  const RuntimeCharacter& source(int i) const { return sources_[i]; }
  const RuntimeCharacter& target(int i) const { return targets_[i]; }
  const SessionOptions& options() const { return options_; }

  // Forgets the motion so far: the next frame starts cold (as the first did).
  void Reset();

 private:
  RetargetSession(std::array<RuntimeCharacter, 2> sources,
                  std::array<RuntimeCharacter, 2> targets, const SessionOptions& options);
  // The per-character retargeting of the naive method and of the first frame's warm start:
  // source rotations, root scaled by the pelvis-height ratio.
  void NaivePose(int i, const Pose& source, Pose* out) const;
  void BuildTargets(const std::array<Pose, 2>& source_poses);
  // Multiplies the weight of every constraint whose target skin vertex is below the partner
  // target's skin at solution_ (SessionOptions::penetration_reweight); returns how many.
  int ReweightPenetratingConstraints();
  // The targets' skinning transforms at solution_ (target_skinning_).
  void SkinSolution();
  // Penetration guard rounds (SessionOptions::guard_rounds).
  void GuardPenetration();
  // Mean weight of constraints_ (not empty).
  double MeanConstraintWeight() const;
  // One more solve of constraints_, warm-started, its counts added to result_.ik.
  void SolveAgain();
  void MeasureInteractionError();

  std::array<RuntimeCharacter, 2> sources_, targets_;
  SessionOptions options_;
  std::array<std::unique_ptr<PosedCharacter>, 2> posed_sources_, posed_targets_;
  CollisionWorkspace collision_;
  std::vector<InteractionPoint> points_;
  std::vector<ik::InteractionConstraint> constraints_;
  std::vector<double> point_errors_m_;
  std::unique_ptr<ik::TwoCharacterIk> ik_;
  std::unique_ptr<PenetrationGuard> guard_;
  std::array<ik::DirectionSet, 2> source_directions_;
  std::array<ik::CharacterTargets, 2> ik_targets_;
  std::array<FootContactDetector, 2> contact_detectors_;
  std::array<std::array<bool, kFootJoints.size()>, 2> foot_locked_{};
  std::array<std::array<Eigen::Vector3d, kFootJoints.size()>, 2> foot_lock_position_{};
  std::array<double, 2> root_height_offset_m_{};  // target minus source rest pelvis height
  std::array<double, 2> naive_scale_{};           // target / source rest pelvis height
  std::array<Pose, 2> solution_, previous_;
  JointTransforms scratch_joints_;
  std::array<SkinningTransforms, 2> target_skinning_;
  bool has_previous_ = false;
  FrameResult result_;
};

}  // namespace aura
