// The quality report of one retargeting run: feed it each frame's figures
// with AddFrame, then ToJson. The JSON object has exactly these keys (units in the names):
//
//   frames                        number of frames added
//   interaction_points {mean, max}
//                                 interaction points per frame (target points after the aura
//                                 mapping, eq. 6-7)
//   interaction_error_cm {weighted_mean, p95}
//                                 |p_t,i - x_i| over every point of every frame, cm: mean
//                                 weighted by eq. 10's w_i; p95 unweighted (interaction_error.h)
//   penetration_cm {max, frac_frames_over_1cm, source_max, source_frac_frames_over_1cm}
//                                 deepest skin vertex of either target inside the other target's
//                                 closed skin, cm (no aura mesh involved: penetration.h), max
//                                 over frames; fraction of frames deeper than 1 cm; the same two
//                                 for the source pair, for reference
//   contact_preservation          of the source skin vertices within 1 cm of the partner, the
//                                 fraction whose target vertex is within 2 cm of the other
//                                 target, pooled over frames (contact_preservation.h), in [0, 1]
//   bone_direction_error_deg {mean}
//                                 angle between target and source world bone directions, degrees,
//                                 mean over frames, both characters and all 51 bones
//   foot_skate_cm {mean}          horizontal slide of a target foot joint per frame while the
//                                 source joint is in ground contact, cm (motion_quality.h)
//   jitter {target, source, ratio}
//                                 mean joint acceleration magnitude, m/s^2, both characters and
//                                 all joints, frames 2..n-1; ratio = target / source
//   solver {iterations_mean, iterations_max, converged_fraction}
//                                 the per-frame IK solve
//   time_ms {<stage>: {p50, p99}, ..., per_frame: {p50, p99}}
//                                 wall-clock milliseconds per frame of each named stage and of
//                                 the whole frame
//
// A figure with nothing to measure (no frames, no interaction points, no source contact, no
// foot contact, a motionless source for the jitter ratio) is null, never a flattering 0 or 1.
#pragma once

#include <array>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <string_view>

#include "core/metrics/contact_preservation.h"
#include "core/metrics/interaction_error.h"
#include "core/metrics/motion_quality.h"
#include "core/metrics/timing.h"
#include "core/skeleton/skeleton.h"

namespace aura::metrics {

struct ReportOptions {
  double frame_rate_hz = 30.0;
  // The two source characters' skeletons: their rest foot heights set the contact detector.
  std::array<Skeleton, 2> source_skeletons;
  FootContactThresholds foot_contact;
  double penetration_flag_m = 0.01;  // a frame counts in frac_frames_over_1cm above this depth
};

struct StageTime {
  std::string_view stage;  // e.g. "skinning", "broad_phase"; not "per_frame" (reserved)
  double ms = 0.0;
};

// One frame of the run; spans and pointers are read during AddFrame only.
struct FrameFigures {
  std::span<const WeightedError> interaction;  // one entry per interaction point
  double target_penetration_m = 0.0;           // PenetrationResult::max_depth_m(), targets
  double source_penetration_m = 0.0;           // the same for the source pair
  ContactCounts contacts;
  int solver_iterations = 0;
  bool solver_converged = true;
  std::span<const StageTime> stages;
  double frame_ms = 0.0;
  // World joint frames (ForwardKinematics) of the pair, A then B; all four required.
  std::array<const JointTransforms*, 2> target_joints{};
  std::array<const JointTransforms*, 2> source_joints{};
};

class RetargetReport {
 public:
  explicit RetargetReport(ReportOptions options);

  // Frames must come in order, one call per frame: foot skate and jitter difference
  // consecutive frames.
  void AddFrame(const FrameFigures& frame);

  int frames() const { return frames_; }
  nlohmann::json ToJson() const;

 private:
  ReportOptions options_;
  int frames_ = 0;

  double points_sum_ = 0.0;
  int points_max_ = 0;
  InteractionErrorAccumulator interaction_;

  double penetration_max_m_ = 0.0, source_penetration_max_m_ = 0.0;
  int frames_over_ = 0, source_frames_over_ = 0;
  ContactCounts contacts_;

  double bone_error_sum_deg_ = 0.0;
  SkateSum skate_;
  double jitter_target_sum_ = 0.0, jitter_source_sum_ = 0.0;
  int jitter_frames_ = 0;
  // The last two frames' joints, [0] the previous, [1] the one before, per character.
  std::array<std::array<JointTransforms, 2>, 2> target_history_{}, source_history_{};

  double iterations_sum_ = 0.0;
  int iterations_max_ = 0, converged_ = 0;
  std::map<std::string, PercentileAccumulator, std::less<>> stage_ms_;
  PercentileAccumulator frame_ms_;
};

}  // namespace aura::metrics
