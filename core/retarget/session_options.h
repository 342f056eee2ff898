// Options of a retargeting session (one two-person stream or batch run): every setting a
// session's output depends on, with its default, so that the batch program (aura-retarget) and
// a stream (aura-server) given the same input and the same options give the same output. Both
// start from these defaults. Validate once with Validate() when the session opens; the
// per-frame path never checks them again.
#pragma once

#include <string>

#include "absl/status/status.h"
#include "core/collision/collision_model.h"
#include "core/collision/interaction_points.h"
#include "core/ik/ik_types.h"
#include "core/retarget/foot_contact.h"

namespace aura {

enum class RetargetMethod {
  kAura,       // the paper's method: all five energies (default)
  kNoSpatial,  // the paper's ablation: Es off (lambda_s = 0)
  kNaive,      // per-character retargeting: copy joint rotations (bone directions), scale the
               // root by the leg-length ratio; no IK, no interaction
};
const char* RetargetMethodName(RetargetMethod method);
bool ParseRetargetMethod(const std::string& name, RetargetMethod* method);

struct SessionOptions {
  RetargetMethod method = RetargetMethod::kAura;
  // lambda of paper eq. (8), defaults (3.0, 1.0, 0.3, 0.5, 0.1), each in [0, 1e6];
  // `smoothness` is the optional temporal term (|q - q_prev|^2), off by default.
  ik::EnergyWeights weights;
  // Paper section 6's temporal interpolation: the applied pose is slerp(q(t-1), q*(t), blend).
  // 1 applies the solve as is.
  double temporal_blend = 1.0;
  // Levenberg-Marquardt iterations per frame (warm-started from the previous frame).
  int max_iterations = 10;
  // A frame's solve ends when an accepted step lowers the cost by less than this fraction.
  // Warm-started from the previous frame, the steps after a 0.1% gain change almost no
  // reported figure (on all four scenes against 1e-6: contact, penetration in cm, bone
  // directions in degrees and interaction error in cm within 0.01, the jitter ratio within
  // 0.01) and cost about half the solve time.
  double function_tolerance = 1e-3;
  // Source frame period, seconds (foot-contact speeds); e.g. 1/30.
  double frame_time_s = 1.0 / 30.0;
  FootContactThresholds foot_contact;
  // Largest number of interaction points kept per frame (the rest are dropped and counted).
  int max_interaction_points = 4096;
  // Profile of eq. (10)'s weights (interaction_points.h). With the paper's, 9 of the 12
  // quality runs (ik_types.h) stay in bounds: a fist punching a taller, thinner partner than
  // the source's stays 1-2.6 cm off the torso (punch onto short + thin: contact_preservation
  // 0.882), and a hug onto short + thin keeps 0.854 of its contacts. kContact keeps 11-12
  // (ik_types.h), 12 with the one-sided guard (penetration_guard.h).
  InteractionFalloff interaction_falloff = InteractionFalloff::kContact;
  // Walk each skin vertex from its tet of the previous frame before the narrow phase proper
  // (narrow_phase.h): the same points at a fraction of the cost in close contact.
  bool temporal_coherence = true;
  // Largest number of them that become Es constraints in the solve: a close hug holds a few
  // thousand points, far more than the pose has degrees of freedom, and the solve's cost grows
  // linearly with them. Past this bound an evenly spaced subset is used with its weights
  // scaled up so that Es keeps its magnitude. 0: all. On the 4 s hug onto tall + heavy, 400
  // (every third point) rather than 600 (every second) costs about 10% less CPU per frame for
  // the same contact (0.995 vs 0.996) and penetration (2.92 vs 2.87 cm).
  int max_ik_constraints = 400;
  // Skin of one target less than this deep inside the other is contact, not penetration
  // (metres): touching skins overlap by a few millimetres in the source clips too, and pushing
  // those apart costs contact. Read by penetration_reweight and the guard below.
  double penetration_tolerance_m = 0.003;
  // Contacts the solve pushed through the partner: after the solve, each Es constraint whose
  // target skin vertex lies more than penetration_tolerance_m below the partner target's skin
  // (by the aura's rest signed distance, linear over the constraint's tet at the solved poses)
  // gets the weight max(w, mean w) times this, and the frame is solved again, warm-started. A
  // least-squares compromise otherwise lets a hand sink a centimetre or two into a bigger
  // partner as it arrives or leaves. It trades contact for depth (a handshake onto short +
  // thin: contact 0.955 -> 0.90, penetration 1.07 -> 0.90 cm at 8), so it is off by default.
  // 1: off.
  double penetration_reweight = 1.0;
  // Re-solves per frame at most (each reweights what is still inside).
  int penetration_rounds = 1;
  // Target skin vertices the solve left more than penetration_tolerance_m inside the other
  // target (penetration_guard.h): each gets a one-sided constraint out to the closest point of
  // the partner's skin, and the frame is solved again, warm-started, at most this many times.
  // Aura method only. Off (0) by default, in the batch program as in a stream: in a close hug
  // each round costs about as much as the rest of the frame (the inside test of a few thousand
  // skin vertices, then a second solve), which a live stream cannot afford. Converting a clip
  // can: `aura-retarget --guard-rounds 2` (and a stream's SessionOpen.penetration_guard_rounds)
  // asks for it. On the four generated scenes onto three target pairs, 2 rounds take the
  // deepest target penetration of the hugs from 2.9-5.2 cm to 1.8-4.0 cm.
  int guard_rounds = 0;
  // Those constraints' weight: this times the frame's mean Es constraint weight.
  double guard_weight = 4.0;
  // Their point lies this far outside the partner's skin, metres.
  double guard_lift_m = 0.002;
  // Deepest vertices given a constraint per target and round.
  int guard_max_per_target = 256;
  // Which source skin vertices are located in the partner's aura (collision_model.h). The
  // default subset is precomputed with each character's collision model; another spacing is
  // chosen when the session opens.
  QuerySpacing query_spacing;
  // Solve the finger joints too. Off: they follow the source's finger rotations, which cuts
  // the unknowns from 318 to 138 (the dense solve is ~10x cheaper).
  bool solve_fingers = false;
  // Also pose the targets after the solve and measure |p_t,i - x_i| per point (the report's
  // interaction error); costs one more skinning pass per frame.
  bool measure_interaction_error = false;

  // OK if usable, else INVALID_ARGUMENT naming the field at fault.
  absl::Status Validate() const;

  // The options of the session's Levenberg-Marquardt solve (two_character_ik.h): `weights`
  // (Es off for kNoSpatial), `max_iterations`, `function_tolerance`, and the finger joints
  // frozen unless `solve_fingers`; everything else at ik::IkOptions' defaults.
  ik::IkOptions IkSolverOptions() const;
};

}  // namespace aura
