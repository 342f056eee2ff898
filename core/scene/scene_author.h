// The IK-driven scene author: turns a scene script (scene_script.h) into two synchronized
// source clips on two characters with the engine's own two-character IK (paper section 6;
// core/ik/two_character_ik.h).
//
// Per frame: the script's envelope e(t) blends each actor's relaxed stance into its hand-built
// reach pose (scene_poses.h, placed from the partner's posed contact site), which gives the
// bone-direction (eq. 11), joint-angle (eq. 14) and root (eq. 12) targets and the feet's
// ground targets (eq. 13); in the contact phase the hand patches (hand_regions.h) are held on
// the partner's skin by interaction constraints (eq. 9) to (tet, barycentric) points of its
// aura (partner_surface.h). One LM solve over both actors, warm-started from the previous
// frame; then skin vertices found inside the partner's closed skin (contact_check.h) get a
// constraint to their closest partner surface point and the frame is solved again (at most
// `repulsion_rounds` times); such constraints stay while the vertex is within 3 mm.
//
// Units and frames: metres, seconds, radians; world frame as in scene_script.h.
#pragma once

#include <array>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "core/retarget/runtime_character.h"
#include "core/scene/contact_check.h"
#include "core/scene/scene_kind.h"

namespace aura::scene {

struct AuthorOptions {
  double fps = 30;               // (0, 240]
  double seconds = 4;            // [1, 60]
  int max_iterations = 12;       // LM iterations per solve
  double contact_weight = 40;    // w_i of each hand-patch constraint (times lambda_s)
  double repulsion_weight = 40;  // w_i of each anti-penetration constraint
  int max_repulsion = 160;       // anti-penetration constraints per actor and round
  int repulsion_rounds = 3;      // extra solves per frame when something penetrates
  double lift_m = 0.0015;        // hand patches rest this far outside the partner's skin

  // OK if usable, else INVALID_ARGUMENT naming the field.
  absl::Status Validate() const;
};

struct AuthoredScene {
  SceneKind kind = SceneKind::kShoulderRub;
  double frame_time_s = 0;
  std::array<std::vector<Pose>, 2> poses;  // per actor, one per frame
  std::vector<bool> contact_phase;         // per frame: inside a hold of the script
  std::vector<FrameContact> contact;       // per frame, measured on the final poses
  std::vector<int> ik_iterations;          // per frame, summed over its solves
  double author_seconds = 0;               // wall time of AuthorScene
};

// `actors`: A then B (their models and collision data). Errors: options out of range.
absl::StatusOr<AuthoredScene> AuthorScene(SceneKind kind,
                                          const std::array<RuntimeCharacter, 2>& actors,
                                          const AuthorOptions& options = {});

// The figures aura-scene --json prints and the tests check.
struct SceneSummary {
  int frames = 0;
  int contact_phase_frames = 0;
  double contact_fraction = 0;        // contact-phase frames with contact distance <= 1 cm
  double min_contact_distance_m = 0;  // over contact-phase frames
  double max_contact_distance_m = 0;  // over contact-phase frames
  double max_penetration_m = 0;       // over all frames
  double p95_penetration_m = 0;       // over all frames
  double mean_ik_iterations = 0;
  double author_seconds = 0;
};
SceneSummary Summarize(const AuthoredScene& scene);

}  // namespace aura::scene
