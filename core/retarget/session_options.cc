#include "core/retarget/session_options.h"

#include <cmath>
#include <sstream>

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

std::string SessionOptions::Validate() const {
  std::ostringstream err;
  const auto bad_weight = [&](const char* name, double w) {
    if (!std::isfinite(w) || w < 0) err << "weights." << name << " = " << w << " must be >= 0; ";
  };
  bad_weight("interaction", weights.interaction);
  bad_weight("direction", weights.direction);
  bad_weight("root", weights.root);
  bad_weight("contact", weights.contact);
  bad_weight("joint_angle", weights.joint_angle);
  bad_weight("smoothness", weights.smoothness);
  if (!(temporal_blend > 0 && temporal_blend <= 1)) {
    err << "temporal_blend = " << temporal_blend << " must be in (0, 1]; ";
  }
  if (max_iterations < 1 || max_iterations > 200) {
    err << "max_iterations = " << max_iterations << " must be in [1, 200]; ";
  }
  if (!(function_tolerance > 0 && function_tolerance < 1)) {
    err << "function_tolerance = " << function_tolerance << " must be in (0, 1); ";
  }
  if (!(frame_time_s > 0 && frame_time_s < 1)) {
    err << "frame_time_s = " << frame_time_s << " must be in (0, 1) s; ";
  }
  if (!(penetration_reweight >= 1 && penetration_reweight <= 1e6)) {
    err << "penetration_reweight = " << penetration_reweight << " must be in [1, 1e6]; ";
  }
  if (penetration_rounds < 0 || penetration_rounds > 10) {
    err << "penetration_rounds = " << penetration_rounds << " must be in [0, 10]; ";
  }
  if (guard_rounds < 0 || guard_rounds > 10) {
    err << "guard_rounds = " << guard_rounds << " must be in [0, 10]; ";
  }
  if (!(guard_weight > 0 && guard_weight <= 1e6)) {
    err << "guard_weight = " << guard_weight << " must be in (0, 1e6]; ";
  }
  if (max_ik_constraints < 0) {
    err << "max_ik_constraints = " << max_ik_constraints << " must be >= 0; ";
  }
  if (max_interaction_points < 1 || max_interaction_points > 1 << 20) {
    err << "max_interaction_points = " << max_interaction_points << " out of range; ";
  }
  std::string s = err.str();
  if (s.size() >= 2) s.resize(s.size() - 2);
  return s;
}

}  // namespace aura
