#include "core/metrics/retarget_report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <string>
#include <vector>

namespace aura::metrics {
namespace {

using nlohmann::json;

std::set<std::string> Keys(const json& object) {
  std::set<std::string> keys;
  for (const auto& item : object.items()) keys.insert(item.key());
  return keys;
}

// Every bone along `direction` (10 cm), root at `root`; the last right-thumb joint moved a
// further `thumb_extra` along its bone (a length change: no direction change, but motion).
JointTransforms Chain(const Eigen::Vector3d& root, const Eigen::Vector3d& direction,
                      double thumb_extra) {
  JointTransforms t;
  t.world_rotation.fill(Eigen::Matrix3d::Identity());
  t.world_position[0] = root;
  for (int j = 1; j < kNumJoints; ++j)
    t.world_position[j] = t.world_position[kJointParents[j]] + 0.1 * direction;
  t.world_position[kRightThumb3] += thumb_extra * direction;
  return t;
}

// Three frames at 30 fps. Sources stand still (feet planted at their rest heights) except a
// thumb tip accelerating along its bone at 0.002 m/frame^2 = 1.8 m/s^2; targets lean 30
// degrees, drift 1 cm/frame along x (constant velocity) and their thumb tip accelerates twice
// as fast as the source's.
TEST(RetargetReport, TinySyntheticRunHasExactShapeAndValues) {
  const double a = 30.0 * std::numbers::pi / 180.0;
  const Eigen::Vector3d up = Eigen::Vector3d::UnitY(), lean(std::sin(a), std::cos(a), 0);
  ReportOptions options;
  options.frame_rate_hz = 30.0;
  const JointTransforms still = Chain(Eigen::Vector3d(0, 1, 0), up, 0.0);
  for (Skeleton& s : options.source_skeletons) {
    for (int j : kFootJoints) s.rest_positions(j, 1) = still.world_position[j].y();
  }
  RetargetReport report(options);

  const std::vector<std::vector<WeightedError>> points = {
      {{1.0, 0.01}}, {{1.0, 0.01}, {3.0, 0.03}}, {}};
  const double target_pen[] = {0.005, 0.015, 0.0}, source_pen[] = {0.02, 0.0, 0.0};
  const ContactCounts contacts[] = {{10, 9}, {0, 0}, {10, 10}};
  const int iterations[] = {5, 7, 6};
  const bool converged[] = {true, false, true};
  for (int t = 0; t < 3; ++t) {
    const JointTransforms source = Chain(Eigen::Vector3d(0, 1, 0), up, 0.001 * t * t);
    const JointTransforms target = Chain(Eigen::Vector3d(0.01 * t, 1, 0), lean, 0.002 * t * t);
    const std::vector<StageTime> stages = {{"skinning", 1.0 + t}, {"ik", 2.0}};
    FrameFigures frame;
    frame.interaction = points[t];
    frame.target_penetration_m = target_pen[t];
    frame.source_penetration_m = source_pen[t];
    frame.contacts = contacts[t];
    frame.solver_iterations = iterations[t];
    frame.solver_converged = converged[t];
    frame.stages = stages;
    frame.frame_ms = 4.0 + t;
    frame.target_joints = {&target, &target};
    frame.source_joints = {&source, &source};
    report.AddFrame(frame);
  }
  const json j = report.ToJson();
  SCOPED_TRACE(j.dump(2));

  EXPECT_EQ(Keys(j), (std::set<std::string>{"frames", "interaction_points", "interaction_error_cm",
                                            "penetration_cm", "contact_preservation",
                                            "bone_direction_error_deg", "foot_skate_cm", "jitter",
                                            "solver", "time_ms"}));
  EXPECT_EQ(Keys(j["interaction_points"]), (std::set<std::string>{"mean", "max"}));
  EXPECT_EQ(Keys(j["interaction_error_cm"]), (std::set<std::string>{"weighted_mean", "p95"}));
  EXPECT_EQ(Keys(j["penetration_cm"]),
            (std::set<std::string>{"max", "frac_frames_over_1cm", "source_max",
                                   "source_frac_frames_over_1cm"}));
  EXPECT_EQ(Keys(j["bone_direction_error_deg"]), (std::set<std::string>{"mean"}));
  EXPECT_EQ(Keys(j["foot_skate_cm"]), (std::set<std::string>{"mean"}));
  EXPECT_EQ(Keys(j["jitter"]), (std::set<std::string>{"target", "source", "ratio"}));
  EXPECT_EQ(Keys(j["solver"]),
            (std::set<std::string>{"iterations_mean", "iterations_max", "converged_fraction"}));
  EXPECT_EQ(Keys(j["time_ms"]), (std::set<std::string>{"skinning", "ik", "per_frame"}));
  for (const char* stage : {"skinning", "ik", "per_frame"}) {
    EXPECT_EQ(Keys(j["time_ms"][stage]), (std::set<std::string>{"p50", "p99"}));
  }

  EXPECT_EQ(j["frames"], 3);
  EXPECT_DOUBLE_EQ(j["interaction_points"]["mean"].get<double>(), 1.0);
  EXPECT_EQ(j["interaction_points"]["max"], 2);
  EXPECT_NEAR(j["interaction_error_cm"]["weighted_mean"].get<double>(), 11.0 / 5.0, 1e-12);
  EXPECT_NEAR(j["interaction_error_cm"]["p95"].get<double>(), 2.8, 1e-12);  // {1, 1, 3}
  EXPECT_NEAR(j["penetration_cm"]["max"].get<double>(), 1.5, 1e-12);
  EXPECT_NEAR(j["penetration_cm"]["frac_frames_over_1cm"].get<double>(), 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(j["penetration_cm"]["source_max"].get<double>(), 2.0, 1e-12);
  EXPECT_NEAR(j["penetration_cm"]["source_frac_frames_over_1cm"].get<double>(), 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(j["contact_preservation"].get<double>(), 19.0 / 20.0, 1e-12);
  EXPECT_NEAR(j["bone_direction_error_deg"]["mean"].get<double>(), 30.0, 1e-9);
  EXPECT_NEAR(j["foot_skate_cm"]["mean"].get<double>(), 1.0, 1e-9);
  EXPECT_NEAR(j["jitter"]["source"].get<double>(), 1.8 / kNumJoints, 1e-9);
  EXPECT_NEAR(j["jitter"]["target"].get<double>(), 3.6 / kNumJoints, 1e-9);
  EXPECT_NEAR(j["jitter"]["ratio"].get<double>(), 2.0, 1e-9);
  EXPECT_DOUBLE_EQ(j["solver"]["iterations_mean"].get<double>(), 6.0);
  EXPECT_EQ(j["solver"]["iterations_max"], 7);
  EXPECT_NEAR(j["solver"]["converged_fraction"].get<double>(), 2.0 / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(j["time_ms"]["skinning"]["p50"].get<double>(), 2.0);
  EXPECT_NEAR(j["time_ms"]["skinning"]["p99"].get<double>(), 2.98, 1e-12);
  EXPECT_DOUBLE_EQ(j["time_ms"]["ik"]["p99"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(j["time_ms"]["per_frame"]["p50"].get<double>(), 5.0);
}

// Nothing measured is reported as null, not as a flattering 0 or 1.
TEST(RetargetReport, EmptyRunReportsNulls) {
  const json j = RetargetReport(ReportOptions{}).ToJson();
  EXPECT_EQ(j["frames"], 0);
  EXPECT_TRUE(j["contact_preservation"].is_null());
  EXPECT_TRUE(j["penetration_cm"]["max"].is_null());
  EXPECT_TRUE(j["interaction_error_cm"]["p95"].is_null());
  EXPECT_TRUE(j["foot_skate_cm"]["mean"].is_null());
  EXPECT_TRUE(j["jitter"]["ratio"].is_null());
  EXPECT_TRUE(j["time_ms"]["per_frame"]["p50"].is_null());
}

}  // namespace
}  // namespace aura::metrics
