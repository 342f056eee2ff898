#include "core/scene/scene_script.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/skeleton/joints.h"

namespace aura::scene {
namespace {

using V3 = Eigen::Vector3d;

// A window at fractions of the clip length.
Window At(double seconds, double start, double full, double hold_end, double end) {
  return {start * seconds, full * seconds, hold_end * seconds, end * seconds};
}

// A palm on the partner's back, beside the spine on the side the arm comes around (the
// actor's right arm passes the partner's left flank; fingers toward the partner's right; the
// left hand mirrors that). The taller A hugs over: its arms pass above B's shoulders to B's
// upper back, elbows raised. B hugs under: its arms pass below A's armpits to A's lower back.
// Each flank then has one arm high and one low; a criss-cross (one arm over and one under
// per actor) links the arms on both flanks, and no pose keeps them apart.
HandGoal HugGoal(int actor, bool left) {
  const bool over = actor == 0;
  HandGoal g;
  g.actor = actor;
  g.left = left;
  g.site_joint = over ? kSpine3 : kSpine1;
  const double side = left ? -1 : 1;  // partner rest X of the site
  g.site_hint_rest = over ? V3(side * 0.06, 0.12, -0.3) : V3(side * 0.06, 0.05, -0.3);
  g.tangent_rest = V3(-side, 0, 0);
  g.pole_actor = over ? V3(1, 0.5, -0.2) : V3(1, -1, -0.2);
  return g;
}

}  // namespace

double SmoothStep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3 - 2 * x);
}

SceneScript MakeScript(SceneKind kind, double seconds) {
  SceneScript s;
  s.kind = kind;
  s.seconds = seconds;
  switch (kind) {
    case SceneKind::kShoulderRub: {
      s.far_m = s.near_m = 0.62;
      s.windows = {At(seconds, 0.03, 0.25, 0.85, 0.98)};
      HandGoal g;
      g.actor = 0;
      g.left = false;
      g.site_joint = kLeftShoulder;
      g.site_hint_rest = V3(-0.035, 0.16, 0.0);  // above the joint, toward the neck
      g.tangent_rest = V3(0, 0, -1);             // fingers over the shoulder, to the back
      g.slide_rest = V3(0.03, 0, 0);             // along the shoulder line
      g.pole_actor = V3(0.6, -1, 0);
      s.goals = {g};
      s.slide_hz = 1.0;
      break;
    }
    case SceneKind::kHug: {
      s.far_m = 0.0;  // near + 0.25, set by the author once near is known
      s.near_m = 0.0;
      // Heads pass beside each other; a wider offset wraps B's forearms tightly round A's
      // far flank.
      s.torso_gap_m = 0.04;
      s.lateral_m = 0.04;
      s.scripted_spine = true;
      s.plant_feet = true;
      s.lean_rad = 16 * std::numbers::pi / 180;
      s.open_arms_m = 0.22;
      s.windows = {At(seconds, 0.03, 0.35, 0.82, 0.98)};
      s.goals = {HugGoal(0, false), HugGoal(0, true), HugGoal(1, false), HugGoal(1, true)};
      break;
    }
    case SceneKind::kHandshake: {
      s.far_m = s.near_m = 0.72;
      s.lateral_m = 0.1;
      s.windows = {At(seconds, 0.03, 0.3, 0.85, 0.98)};
      // B's right palm goes to a point between the actors, facing world -X (its left); A's
      // right palm meets B's palm, fingers along B's wrist.
      HandGoal b;
      b.actor = 1;
      b.left = false;
      b.partner_site = false;
      b.free_point = V3(0.012, -0.08, 0);
      b.free_normal = V3(1, 0, 0);    // B's palm faces -X: the surface it meets faces +X
      b.tangent_rest = V3(0, 0, -1);  // fingers toward A
      b.pole_actor = V3(0.5, -1, -0.3);
      HandGoal a;
      a.actor = 0;
      a.left = false;
      a.site_joint = kRightWrist;
      a.on_partner_palm = true;
      a.pole_actor = V3(0.5, -1, -0.3);
      s.goals = {b, a};
      s.pump_hz = 2.0;
      s.pump_m = 0.045;
      break;
    }
    case SceneKind::kPunch: {
      s.far_m = s.near_m = 0.66;
      s.lean_rad = 5 * std::numbers::pi / 180;
      s.fist = true;
      s.windows = {At(seconds, 0.05, 0.24, 0.36, 0.52), At(seconds, 0.54, 0.72, 0.84, 0.98)};
      HandGoal g;
      g.actor = 0;
      g.left = false;
      g.region = HandRegion::kFist;
      g.tangent_rest = V3(0, -1, 0);  // palm down
      g.pole_actor = V3(0.5, -1, -0.3);
      g.site_joint = kSpine1;  // belly
      g.site_hint_rest = V3(0.03, 0.06, 0.3);
      g.windows = 1u;
      HandGoal chest = g;
      chest.site_joint = kSpine3;
      chest.site_hint_rest = V3(0.04, -0.02, 0.3);
      chest.windows = 2u;
      s.goals = {g, chest};
      break;
    }
  }
  return s;
}

ScriptSample SampleScript(const SceneScript& script, double t) {
  ScriptSample out;
  double best_gap = 1e30;
  for (int k = 0; k < static_cast<int>(script.windows.size()); ++k) {
    const Window& w = script.windows[k];
    const double gap = t < w.start ? w.start - t : (t > w.end ? t - w.end : 0.0);
    if (gap < best_gap) best_gap = gap, out.window = k;
  }
  if (out.window < 0) return out;
  const Window& w = script.windows[out.window];
  if (t <= w.full) {
    out.envelope = SmoothStep((t - w.start) / (w.full - w.start));
  } else if (t <= w.hold_end) {
    out.envelope = 1;
  } else {
    out.envelope = SmoothStep((w.end - t) / (w.end - w.hold_end));
  }
  out.contact_phase = t >= w.full && t <= w.hold_end;
  // Hold motion starts at 0 on reaching the hold and fades out over the release.
  const double since = std::max(0.0, t - w.full);
  const double fade = std::min(SmoothStep(since / 0.15), out.envelope);
  out.slide = fade * std::sin(2 * std::numbers::pi * script.slide_hz * since);
  out.pump_m = fade * script.pump_m * std::sin(2 * std::numbers::pi * script.pump_hz * since);
  return out;
}

}  // namespace aura::scene
