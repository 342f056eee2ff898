#include "core/scene/scene_plan.h"

#include <algorithm>
#include <numbers>

#include "core/aura/body_parts.h"
#include "core/body/proportions.h"
#include "core/scene/scene_poses.h"

namespace aura::scene {
namespace {

using V3 = Eigen::Vector3d;

// How far the torso (pelvis, spine and chest parts) reaches in front of the pelvis in the
// leaned stance, metres.
double TorsoFront(const CharacterModel& model, double lean) {
  const Pose pose = StancePose(model.body.skeleton, Eigen::Vector2d::Zero(), false, lean);
  JointTransforms joints;
  SkinningTransforms world_from_rest;
  ForwardKinematics(model.body.skeleton, pose, &joints);
  ComputeSkinningTransforms(model.body.skeleton, joints, &world_from_rest);
  double front = 0;
  for (int v = 0; v < model.body.skin.V.rows(); ++v) {
    const int part = PartOfJoint(model.body.weights.DominantJoint(v));
    if (part != kPartPelvis && part != kPartSpine && part != kPartChest) continue;
    front = std::max(front, SkinnedVertex(model, world_from_rest, v).z());
  }
  return front;
}

}  // namespace

Pose ScenePlan::Stance(int actor, double sep, double lean) const {
  const double side = actor == 0 ? script.lateral_m : -script.lateral_m;  // toward own left
  const Eigen::Vector2d xz(side, actor == 0 ? 0.0 : sep);
  Pose pose = StancePose(actors[actor].model->body.skeleton, xz, actor == 1, lean);
  return pose;
}

bool ScenePlan::Active(int goal, int window) const {
  return window >= 0 && window < 32 && ((script.goals[goal].windows >> window) & 1u);
}

SurfacePoint ScenePlan::Site(int goal, double param, V3* tangent_rest) const {
  const HandGoal& g = script.goals[goal];
  const int partner = 1 - g.actor;
  const CharacterModel& pm = *actors[partner].model;
  if (g.on_partner_palm) {
    // The partner's palm centre; fingers opposite to the partner's own.
    const HandPatch palm =
        PickHandPatch(pm, g.left, HandRegion::kPalm, Pose::Rest(pm.body.skeleton));
    *tangent_rest = -HandFrameOf(pm.body.skeleton, g.left).u;
    return surfaces[partner]->Project(pm.body.skin.V.row(palm.vertices[0]).transpose(), lift_m);
  }
  *tangent_rest = g.tangent_rest;
  const V3 hint = pm.body.skeleton.rest_positions.row(g.site_joint).transpose() + g.site_hint_rest +
                  param * g.slide_rest;
  return surfaces[partner]->Project(hint, lift_m);
}

std::unique_ptr<ScenePlan> MakeScenePlan(const SceneScript& script,
                                         const std::array<RuntimeCharacter, 2>& actors,
                                         double lift_m) {
  auto plan = std::make_unique<ScenePlan>();
  plan->script = script;
  plan->actors = actors;
  plan->lift_m = lift_m;
  for (int i = 0; i < 2; ++i)
    plan->surfaces[i] = std::make_unique<PartnerSurface>(*actors[i].model);
  plan->far_m = script.far_m;
  plan->near_m = script.near_m;
  if (script.near_m <= 0) {
    plan->near_m = TorsoFront(*actors[0].model, script.lean_rad) +
                   TorsoFront(*actors[1].model, script.lean_rad) + script.torso_gap_m;
    plan->far_m = plan->near_m + 0.25;
  }
  for (const HandGoal& g : script.goals) {
    Pose hand = Pose::Rest(actors[g.actor].model->body.skeleton);
    if (g.region == HandRegion::kFist)
      CurlFingers(actors[g.actor].model->body.skeleton, g.left, 1, &hand);
    plan->patches.push_back(PickHandPatch(*actors[g.actor].model, g.left, g.region, hand));
  }

  const double elbow_y = 0.5 * (actors[0].model->body.skeleton.rest_positions(kRightElbow, 1) +
                                actors[1].model->body.skeleton.rest_positions(kRightElbow, 1));
  plan->reach.resize(script.windows.size());
  if (script.open_arms_m > 0) plan->open.resize(script.windows.size());
  for (int key = 0;
       key < (script.open_arms_m > 0 ? 4 : 2) * static_cast<int>(script.windows.size()); ++key) {
    const int w = key % static_cast<int>(script.windows.size());
    const int variant = (key / static_cast<int>(script.windows.size())) % 2;
    const bool open = key >= 2 * static_cast<int>(script.windows.size());
    const double param = variant == 0 ? -1.0 : 1.0;
    std::array<Pose, 2>& poses = open ? plan->open[w][variant] : plan->reach[w][variant];
    for (int i = 0; i < 2; ++i) {
      poses[i] = plan->Stance(i, plan->near_m, script.lean_rad);
      if (script.fist && i == 0) CurlFingers(actors[0].model->body.skeleton, false, 1, &poses[0]);
    }
    for (int k = 0; k < static_cast<int>(script.goals.size()); ++k) {
      if (!plan->Active(k, w)) continue;
      const HandGoal& g = script.goals[k];
      const Skeleton& skel = actors[g.actor].model->body.skeleton;
      V3 P, N, T1;
      if (!g.partner_site) {
        P = V3(0, elbow_y, 0.5 * plan->near_m) + g.free_point + V3(0, param * script.pump_m, 0);
        N = g.free_normal.normalized();
        T1 = g.tangent_rest;
      } else {
        const int partner = 1 - g.actor;
        const Skeleton& ps = actors[partner].model->body.skeleton;
        V3 tangent;
        const SurfacePoint site = plan->Site(k, param, &tangent);
        JointTransforms pj;
        SkinningTransforms pw;
        ForwardKinematics(ps, poses[partner], &pj);
        ComputeSkinningTransforms(ps, pj, &pw);
        const int joint = g.on_partner_palm ? (g.left ? kLeftWrist : kRightWrist) : g.site_joint;
        P = pw[joint] * site.rest_point;
        N = pw[joint].linear() * site.rest_normal;
        T1 = pw[joint].linear() * tangent;
      }
      const Eigen::Matrix3d frame = SiteFrame(N, T1);
      const Eigen::Matrix3d wrist_rot = frame * plan->patches[k].contact_frame.transpose();
      V3 wrist = P + lift_m * N - wrist_rot * plan->patches[k].centre_offset;
      const double facing = g.actor == 0 ? 1 : -1;  // actor frame X -> world X
      if (open) wrist.x() += facing * (g.left ? 1 : -1) * script.open_arms_m;
      const V3 pole_actor(g.left ? g.pole_actor.x() : -g.pole_actor.x(), g.pole_actor.y(),
                          g.pole_actor.z());
      const V3 pole =
          g.actor == 0 ? pole_actor : V3(-pole_actor.x(), pole_actor.y(), -pole_actor.z());
      ReachArm(skel, g.left, wrist, wrist_rot, pole, &poses[g.actor]);
    }
  }
  return plan;
}

}  // namespace aura::scene
