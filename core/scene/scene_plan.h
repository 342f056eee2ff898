// A scene's plan on two particular characters: everything the author needs that does not
// change per frame, derived once from the script and the characters' rest data. The hand
// patches, the partner surfaces for picking, the separations and the hand-built key poses
// (stance and reach) that the per-frame targets blend between.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "core/retarget/runtime_character.h"
#include "core/scene/hand_regions.h"
#include "core/scene/partner_surface.h"
#include "core/scene/scene_script.h"
#include "core/skeleton/skeleton.h"

namespace aura::scene {

struct ScenePlan {
  SceneScript script;
  std::array<RuntimeCharacter, 2> actors;
  std::array<std::unique_ptr<PartnerSurface>, 2> surfaces;  // [i]: actor i as a partner
  std::vector<HandPatch> patches;                           // per script goal
  double far_m = 0, near_m = 0;                             // pelvis separations
  double lift_m = 0.0015;
  // reach[window][variant][actor]: the contact key pose at slide/pump -1 (variant 0) and +1
  // (variant 1), on the near stance. Actors without a goal in a window keep the stance.
  std::vector<std::array<std::array<Pose, 2>, 2>> reach;
  // The same with open arms (script.open_arms_m > 0), else empty.
  std::vector<std::array<std::array<Pose, 2>, 2>> open;

  // Stance of actor i at separation sep, spine leaned by `lean` (scene_poses.h).
  Pose Stance(int actor, double sep, double lean) const;
  // The partner site of goal g at hold parameter `param` in [-1, 1] (rest frame of the
  // partner), and the tangent the contact frame's t1 should follow there.
  SurfacePoint Site(int goal, double param, Eigen::Vector3d* tangent_rest) const;
  // Is goal g active in window w?
  bool Active(int goal, int window) const;
};

// Builds the plan; `lift_m` as AuthorOptions::lift_m.
std::unique_ptr<ScenePlan> MakeScenePlan(const SceneScript& script,
                                         const std::array<RuntimeCharacter, 2>& actors,
                                         double lift_m);

}  // namespace aura::scene
