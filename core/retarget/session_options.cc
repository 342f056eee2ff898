#include "core/retarget/session_options.h"

#include <utility>

#include "absl/strings/str_cat.h"

namespace aura {

const char* RetargetMethodName(RetargetMethod method) {
  switch (method) {
    case RetargetMethod::kAura: return "aura";
    case RetargetMethod::kNoSpatial: return "no-spatial";
    case RetargetMethod::kNaive: return "naive";
  }
  return "unknown";
}

bool ParseRetargetMethod(const std::string& name, RetargetMethod* method) {
  for (RetargetMethod m :
       {RetargetMethod::kAura, RetargetMethod::kNoSpatial, RetargetMethod::kNaive}) {
    if (name == RetargetMethodName(m)) {
      *method = m;
      return true;
    }
  }
  return false;
}

namespace {

absl::Status Invalid(const char* field, double value, const char* what) {
  return absl::InvalidArgumentError(absl::StrCat(field, ": ", value, " ", what));
}

bool IsFingerJoint(int joint) { return joint >= kLeftIndex1; }

}  // namespace

absl::Status SessionOptions::Validate() const {
  for (const auto& [name, w] : {std::pair{"weights.interaction", weights.interaction},
                                {"weights.direction", weights.direction},
                                {"weights.root", weights.root},
                                {"weights.contact", weights.contact},
                                {"weights.joint_angle", weights.joint_angle},
                                {"weights.smoothness", weights.smoothness}}) {
    if (!(w >= 0 && w <= 1e6)) return Invalid(name, w, "is not a weight in [0, 1e6]");
  }
  if (!(temporal_blend > 0 && temporal_blend <= 1)) {
    return Invalid("temporal_blend", temporal_blend, "is not in (0, 1]");
  }
  if (max_iterations < 1 || max_iterations > 200) {
    return Invalid("max_iterations", max_iterations, "is not in [1, 200]");
  }
  if (!(function_tolerance > 0 && function_tolerance < 1)) {
    return Invalid("function_tolerance", function_tolerance, "is not in (0, 1)");
  }
  if (!(frame_time_s > 0 && frame_time_s <= 1)) {
    return Invalid("frame_time_s", frame_time_s, "s is not in (0, 1] s");
  }
  if (!(penetration_tolerance_m >= 0 && penetration_tolerance_m <= 0.1)) {
    return Invalid("penetration_tolerance_m", penetration_tolerance_m, "m is not in [0, 0.1] m");
  }
  if (!(penetration_reweight >= 1 && penetration_reweight <= 1e6)) {
    return Invalid("penetration_reweight", penetration_reweight, "is not in [1, 1e6]");
  }
  if (penetration_rounds < 0 || penetration_rounds > 10) {
    return Invalid("penetration_rounds", penetration_rounds, "is not in [0, 10]");
  }
  if (guard_rounds < 0 || guard_rounds > 10) {
    return Invalid("guard_rounds", guard_rounds, "is not in [0, 10]");
  }
  if (!(guard_weight > 0 && guard_weight <= 1e6)) {
    return Invalid("guard_weight", guard_weight, "is not in (0, 1e6]");
  }
  if (!(guard_lift_m >= 0 && guard_lift_m <= 0.1)) {
    return Invalid("guard_lift_m", guard_lift_m, "m is not in [0, 0.1] m");
  }
  if (guard_max_per_target < 1 || guard_max_per_target > 1 << 20) {
    return Invalid("guard_max_per_target", guard_max_per_target, "is not in [1, 2^20]");
  }
  for (const auto& [name, spacing] : {std::pair{"query_spacing.body_m", query_spacing.body_m},
                                      {"query_spacing.hand_m", query_spacing.hand_m}}) {
    if (!(spacing >= 0 && spacing <= 1)) return Invalid(name, spacing, "m is not in [0, 1] m");
  }
  if (max_ik_constraints < 0) {
    return Invalid("max_ik_constraints", max_ik_constraints, "is not >= 0");
  }
  if (max_interaction_points < 1 || max_interaction_points > 1 << 20) {
    return Invalid("max_interaction_points", max_interaction_points, "is not in [1, 2^20]");
  }
  return absl::OkStatus();
}

ik::IkOptions SessionOptions::IkSolverOptions() const {
  ik::IkOptions ik;
  ik.weights = weights;
  if (method == RetargetMethod::kNoSpatial) ik.weights.interaction = 0;
  ik.lm.max_iterations = max_iterations;
  ik.lm.function_tolerance = function_tolerance;
  if (!solve_fingers) {
    for (auto& character : ik.optimize_joint) {
      for (int j = 0; j < kNumJoints; ++j) character[j] = !IsFingerJoint(j);
    }
  }
  return ik;
}

}  // namespace aura
