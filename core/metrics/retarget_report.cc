#include "core/metrics/retarget_report.h"

#include <algorithm>
#include <cassert>
#include <utility>

namespace aura::metrics {
namespace {

using nlohmann::json;

// null for an undefined figure (see the header).
json MaybeNumber(bool defined, double value) { return defined ? json(value) : json(nullptr); }

}  // namespace

RetargetReport::RetargetReport(ReportOptions options) : options_(std::move(options)) {
  assert(options_.frame_rate_hz > 0.0 && "RetargetReport: frame rate must be positive");
}

void RetargetReport::AddFrame(const FrameFigures& frame) {
  for (int c = 0; c < 2; ++c) {
    assert(frame.target_joints[c] != nullptr && frame.source_joints[c] != nullptr &&
           "RetargetReport::AddFrame: joint frames of all four characters are required");
  }
  const int points = static_cast<int>(frame.interaction.size());
  points_sum_ += points;
  points_max_ = std::max(points_max_, points);
  interaction_.AddFrame(frame.interaction);

  penetration_max_m_ = std::max(penetration_max_m_, frame.target_penetration_m);
  source_penetration_max_m_ = std::max(source_penetration_max_m_, frame.source_penetration_m);
  frames_over_ += frame.target_penetration_m > options_.penetration_flag_m;
  source_frames_over_ += frame.source_penetration_m > options_.penetration_flag_m;
  contacts_ += frame.contacts;

  double bone_error = 0.0, jitter_target = 0.0, jitter_source = 0.0;
  for (int c = 0; c < 2; ++c) {
    const JointTransforms& target = *frame.target_joints[c];
    const JointTransforms& source = *frame.source_joints[c];
    bone_error += 0.5 * BoneDirectionErrorDeg(target, source);
    auto& target_past = target_history_[c];
    auto& source_past = source_history_[c];
    if (frames_ >= 1) {
      // Same detector as the IK's Eg indicator, run on the source.
      FootContacts contacts;
      for (std::size_t k = 0; k < kFootJoints.size(); ++k) {
        const int j = kFootJoints[k];
        contacts[k] = IsFootInContact(source_past[0].world_position[j], source.world_position[j],
                                      options_.source_skeletons[c].rest_positions(j, 1),
                                      options_.frame_rate_hz, options_.foot_contact);
      }
      AddFootSkate(target_past[0], target, contacts, &skate_);
    }
    if (frames_ >= 2) {
      jitter_target += 0.5 * MeanJointAcceleration(target_past[1], target_past[0], target,
                                                   options_.frame_rate_hz);
      jitter_source += 0.5 * MeanJointAcceleration(source_past[1], source_past[0], source,
                                                   options_.frame_rate_hz);
    }
    target_past[1] = target_past[0];
    target_past[0] = target;
    source_past[1] = source_past[0];
    source_past[0] = source;
  }
  bone_error_sum_deg_ += bone_error;
  if (frames_ >= 2) {
    jitter_target_sum_ += jitter_target;
    jitter_source_sum_ += jitter_source;
    ++jitter_frames_;
  }

  iterations_sum_ += frame.solver_iterations;
  iterations_max_ = std::max(iterations_max_, frame.solver_iterations);
  converged_ += frame.solver_converged;
  for (const StageTime& stage : frame.stages) {
    assert(stage.stage != "per_frame" && "RetargetReport: 'per_frame' is a reserved stage name");
    auto it = stage_ms_.find(stage.stage);
    if (it == stage_ms_.end())
      it = stage_ms_.emplace(std::string(stage.stage), PercentileAccumulator()).first;
    it->second.Add(stage.ms);
  }
  frame_ms_.Add(frame.frame_ms);
  ++frames_;
}

json RetargetReport::ToJson() const {
  const bool any = frames_ > 0;
  const double n = any ? static_cast<double>(frames_) : 1.0;
  const bool any_points = interaction_.num_points() > 0;
  json report;
  report["frames"] = frames_;
  report["interaction_points"] = {{"mean", MaybeNumber(any, points_sum_ / n)},
                                  {"max", MaybeNumber(any, points_max_)}};
  report["interaction_error_cm"] = {
      {"weighted_mean", MaybeNumber(any_points, interaction_.WeightedMeanCm())},
      {"p95", MaybeNumber(any_points, interaction_.P95Cm())}};
  report["penetration_cm"] = {
      {"max", MaybeNumber(any, 100.0 * penetration_max_m_)},
      {"frac_frames_over_1cm", MaybeNumber(any, frames_over_ / n)},
      {"source_max", MaybeNumber(any, 100.0 * source_penetration_max_m_)},
      {"source_frac_frames_over_1cm", MaybeNumber(any, source_frames_over_ / n)}};
  report["contact_preservation"] = MaybeNumber(contacts_.source_contacts > 0, contacts_.fraction());
  report["bone_direction_error_deg"] = {{"mean", MaybeNumber(any, bone_error_sum_deg_ / n)}};
  report["foot_skate_cm"] = {
      {"mean", MaybeNumber(skate_.count > 0,
                           skate_.count > 0 ? 100.0 * skate_.sum_m / skate_.count : 0.0)}};
  const double jf = jitter_frames_ > 0 ? static_cast<double>(jitter_frames_) : 1.0;
  const double jitter_target = jitter_target_sum_ / jf, jitter_source = jitter_source_sum_ / jf;
  report["jitter"] = {
      {"target", MaybeNumber(jitter_frames_ > 0, jitter_target)},
      {"source", MaybeNumber(jitter_frames_ > 0, jitter_source)},
      {"ratio", MaybeNumber(jitter_frames_ > 0 && jitter_source > 0.0,
                            jitter_source > 0.0 ? jitter_target / jitter_source : 0.0)}};
  report["solver"] = {{"iterations_mean", MaybeNumber(any, iterations_sum_ / n)},
                      {"iterations_max", MaybeNumber(any, iterations_max_)},
                      {"converged_fraction", MaybeNumber(any, converged_ / n)}};
  json times = json::object();
  auto percentiles = [](const PercentileAccumulator& acc) {
    const SampleSummary s = acc.Summary();
    return json{{"p50", MaybeNumber(s.count > 0, s.p50)}, {"p99", MaybeNumber(s.count > 0, s.p99)}};
  };
  for (const auto& [stage, acc] : stage_ms_) times[stage] = percentiles(acc);
  times["per_frame"] = percentiles(frame_ms_);
  report["time_ms"] = times;
  return report;
}

}  // namespace aura::metrics
