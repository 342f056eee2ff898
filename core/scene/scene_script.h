// The keyframed intent of a scene (its script): where the two actors stand, which hands reach
// for which partner surface site, and when. Everything here is plain data and smooth functions
// of time; scene_author.cc turns it into IK targets.
//
// Frames: A (actor 0) stands at the world origin facing +Z; B (actor 1) faces A (turned 180
// degrees about +Y) with its pelvis `separation` metres along +Z. Each actor may also shift
// sideways (world X) by `lateral_m`. Rest-frame vectors (site hints, finger directions) are in
// the named character's own rest frame (metres, +Y up, facing +Z, its left at +X).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/scene/scene_kind.h"

namespace aura::scene {

enum class HandRegion { kPalm, kFist };

// One hand's contact goal: actor `actor`'s `left` hand puts its `region` on the partner's skin
// near `site_hint_rest` (projected onto the partner's rest skin), or (free goal, partner_site
// false) on the world point `free_point` with the given world contact frame.
struct HandGoal {
  int actor = 0;
  bool left = false;
  HandRegion region = HandRegion::kPalm;
  bool partner_site = true;
  // The site is the partner's own palm on the same side (its centre and finger axis replace
  // site_hint_rest and tangent_rest; the fingers point opposite to the partner's).
  bool on_partner_palm = false;
  int site_joint = 0;  // partner joint the site moves with
  // Offset of the site from the partner's rest site_joint position, partner rest frame, metres.
  Eigen::Vector3d site_hint_rest = Eigen::Vector3d::Zero();
  // Direction the region's first tangent (palm: the fingers; fist: the palm normal) should
  // take on the site, projected onto the tangent plane. Partner rest frame (or world, free).
  Eigen::Vector3d tangent_rest = Eigen::Vector3d::UnitZ();
  // Site displacement at slide = +1 (partner rest frame), e.g. along the shoulder.
  Eigen::Vector3d slide_rest = Eigen::Vector3d::Zero();
  // Free goal (world): contact point relative to (0, mean rest elbow height of the actors,
  // separation / 2), and the outward normal of the surface it meets.
  Eigen::Vector3d free_point = Eigen::Vector3d::Zero();
  Eigen::Vector3d free_normal = Eigen::Vector3d::UnitX();
  // Elbow hint in the reaching actor's frame: x = outward (away from the midline), y = up,
  // z = forward.
  Eigen::Vector3d pole_actor = Eigen::Vector3d(0.4, -1, 0);
  // Which envelope windows this goal is active in (bit k = window k).
  unsigned windows = ~0u;
};

// A window of the contact envelope: 0 before `start`, smoothstep up to 1 at `full`, 1 until
// `hold_end`, smoothstep down to 0 at `end`. Seconds.
struct Window {
  double start, full, hold_end, end;
};

struct SceneScript {
  SceneKind kind = SceneKind::kShoulderRub;
  double seconds = 4;
  // Pelvis separation along Z: `far_m` with the envelope at 0, `near_m` at 1 (blended by it).
  // near_m <= 0: computed by the author so that the torsos are `torso_gap_m` apart.
  double far_m = 0.7, near_m = 0.7, torso_gap_m = 0.01;
  double lateral_m = 0;  // each actor's shift toward its own left, metres
  double lean_rad = 0;   // forward lean of the spine in the contact pose
  bool fist = false;     // A's right hand closes into a fist with the envelope
  // The spine joints take the key pose's rotations instead of being solved: for contacts on
  // the partner's back, which the IK would otherwise reach by twisting the partner's spine.
  bool scripted_spine = false;
  // Ground targets (eq. 13) hold the feet where the stance puts them. Needed where the
  // partner is pulled in at the hips (the hug lifts a leg without them); off elsewhere, as on
  // the short handshake they raise the penetration (0.35 -> 0.86 cm).
  bool plant_feet = false;
  // > 0: the arms first open (each wrist this far outward of its contact pose, toward the
  // actor's side) and then close onto the partner, so they pass around the partner's flanks.
  double open_arms_m = 0;
  std::vector<Window> windows;
  std::vector<HandGoal> goals;
  // Motion during the hold: slide parameter in [-1, 1] (sites move by slide_rest) and a
  // vertical pump of free goals, both sinusoidal, faded in and out with the hold.
  double slide_hz = 0, pump_hz = 0, pump_m = 0;
};

// The script of `kind`, lasting `seconds` (windows scale with it; >= 1 s).
SceneScript MakeScript(SceneKind kind, double seconds);

// The script at time t (seconds).
struct ScriptSample {
  double envelope = 0;         // in [0, 1]
  int window = -1;             // the window t falls in (nearest one), -1 if none
  bool contact_phase = false;  // inside a hold (envelope == 1)
  double slide = 0;            // in [-1, 1]
  double pump_m = 0;           // vertical offset of free goals, metres
};
ScriptSample SampleScript(const SceneScript& script, double t);

// Smoothstep 3x^2 - 2x^3 of x clamped to [0, 1].
double SmoothStep(double x);

}  // namespace aura::scene
