#include "core/scene/scene_author.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "core/ik/pose_blend.h"
#include "core/ik/two_character_ik.h"
#include "core/scene/scene_plan.h"

namespace aura::scene {
namespace {

constexpr std::array<int, 4> kFeet = {kLeftAnkle, kRightAnkle, kLeftFoot, kRightFoot};
constexpr double kStickyRange_m = 0.003;  // anti-penetration constraints stay this close

ik::IkCharacter IkCharacterOf(const CharacterModel& m) {
  return ik::IkCharacter{m.body.skeleton, m.body.skin.V, m.body.weights,
                         m.aura.V,        m.aura.T,      m.aura.weights};
}

// Fingers follow the script, except on hands that touch the partner: those may bend so
// their fingers lie on the partner's surface instead of in it.
ik::IkOptions SceneIkOptions(const AuthorOptions& o, const SceneScript& script) {
  ik::IkOptions ik;
  // These weights were tuned with the position energies in metres: divided by their scale
  // (ik_types.h) they keep that balance.
  constexpr double kMetres = 1.0 / ik::kPositionEnergyScale;
  ik.weights.interaction *= kMetres;
  ik.weights.root = 200 * kMetres;      // the script places the pelvis; keep it there
  ik.weights.contact = 1000 * kMetres;  // feet stay planted
  ik.weights.smoothness = 0.2;
  // Fingers of touching hands hold their shape loosely so they can lie on the partner.
  for (int j = kLeftIndex1; j < kNumJoints; ++j) ik.directions.bone_alpha[j] = 0.2;
  ik.lm.max_iterations = o.max_iterations;
  ik.lm.function_tolerance = 1e-8;
  for (auto& per_actor : ik.optimize_joint) {
    for (int j = kLeftIndex1; j < kNumJoints; ++j) per_actor[j] = false;
    // Bone directions do not see a turn of a spine joint about its own bone, so contacts on
    // the partner's back would twist spine1 half round (spine2 turning back) to carry the
    // back's skin to the hands, folding the skin.
    if (script.scripted_spine) {
      for (int j : {kSpine1, kSpine2, kSpine3}) per_actor[j] = false;
    }
  }
  for (const HandGoal& g : script.goals) {
    const int first = g.left ? kLeftIndex1 : kRightIndex1;
    for (int j = first; j < first + 15; ++j) ik.optimize_joint[g.actor][j] = true;
  }
  return ik;
}

// Targets of one actor from its blended key pose.
void FillTargets(const Skeleton& skeleton, const ik::DirectionSet& set, const Pose& key,
                 bool plant_feet, ik::CharacterTargets* out) {
  JointTransforms joints;
  ForwardKinematics(skeleton, key, &joints);
  out->root_position = key.root_position;
  ik::ComputeDirections(set, joints, &out->directions);
  // Feet stay where the key pose (the stance's legs) puts them: on the ground (eq. 13).
  out->num_positions = 0;
  if (!plant_feet) return;
  for (int j : kFeet) out->positions[out->num_positions++] = {j, joints.world_position[j], 1.0};
}

// Anti-penetration constraints for the checker's current poses: every vertex deeper than
// 0.5 mm (up to max per actor, deepest first) and every previous one still within reach.
void Repulsion(const ContactChecker& checker, const ScenePlan& plan, const AuthorOptions& o,
               std::vector<ik::InteractionConstraint>* sticky) {
  std::vector<ik::InteractionConstraint> next;
  for (int actor = 0; actor < 2; ++actor) {
    const std::vector<Penetration> inside = checker.Penetrating(actor, 0.0005);
    std::vector<int> chosen;
    for (const Penetration& p : inside) {
      if (static_cast<int>(chosen.size()) >= o.max_repulsion) break;
      chosen.push_back(p.vertex);
    }
    for (const ik::InteractionConstraint& c : *sticky) {
      if (c.character == actor && checker.SignedDistance(actor, c.skin_vertex) < kStickyRange_m &&
          std::find(chosen.begin(), chosen.end(), c.skin_vertex) == chosen.end()) {
        chosen.push_back(c.skin_vertex);
      }
    }
    const std::vector<Penetration> all = checker.Penetrating(actor, -kStickyRange_m);
    for (const Penetration& p : all) {
      if (p.partner_face < 0 || std::find(chosen.begin(), chosen.end(), p.vertex) == chosen.end())
        continue;
      const SurfacePoint s =
          plan.surfaces[1 - actor]->OnFace(p.partner_face, p.face_barycentric, 0.002);
      if (s.tet < 0) continue;  // a pruned gap
      next.push_back({actor, p.vertex, s.tet, s.barycentric, o.repulsion_weight});
    }
  }
  *sticky = std::move(next);
}

}  // namespace

absl::Status AuthorOptions::Validate() const {
  const auto invalid = [](const char* field, double value, const char* range) {
    return absl::InvalidArgumentError(absl::StrCat(field, " ", value, " not in ", range));
  };
  if (!(fps > 0 && fps <= 240)) return invalid("fps", fps, "(0, 240]");
  if (!(seconds >= 1 && seconds <= 60)) return invalid("seconds", seconds, "[1, 60]");
  if (max_iterations < 1 || max_iterations > 200) {
    return invalid("max_iterations", max_iterations, "[1, 200]");
  }
  if (!(contact_weight >= 0 && contact_weight <= 1e6)) {
    return invalid("contact_weight", contact_weight, "[0, 1e6]");
  }
  if (!(repulsion_weight >= 0 && repulsion_weight <= 1e6)) {
    return invalid("repulsion_weight", repulsion_weight, "[0, 1e6]");
  }
  if (max_repulsion < 0) return invalid("max_repulsion", max_repulsion, "[0, inf)");
  if (repulsion_rounds < 0 || repulsion_rounds > 10) {
    return invalid("repulsion_rounds", repulsion_rounds, "[0, 10]");
  }
  if (!(lift_m >= 0 && lift_m <= 0.1)) return invalid("lift_m", lift_m, "[0, 0.1] m");
  return absl::OkStatus();
}

absl::StatusOr<AuthoredScene> AuthorScene(SceneKind kind,
                                          const std::array<RuntimeCharacter, 2>& actors,
                                          const AuthorOptions& o) {
  if (absl::Status s = o.Validate(); !s.ok()) return s;
  for (int i = 0; i < 2; ++i) {
    if (!actors[i].model || !actors[i].collision)
      return absl::InvalidArgumentError("actor without model");
  }
  const auto start = std::chrono::steady_clock::now();
  const std::unique_ptr<ScenePlan> plan =
      MakeScenePlan(MakeScript(kind, o.seconds), actors, o.lift_m);
  const SceneScript& script = plan->script;
  const std::array<const Skeleton*, 2> skel = {&actors[0].model->body.skeleton,
                                               &actors[1].model->body.skeleton};
  ik::TwoCharacterIk ik(IkCharacterOf(*actors[0].model), IkCharacterOf(*actors[1].model),
                        SceneIkOptions(o, script));
  ContactChecker checker(actors);

  AuthoredScene out;
  out.kind = kind;
  out.frame_time_s = 1 / o.fps;
  const int frames = static_cast<int>(std::lround(o.seconds * o.fps)) + 1;
  std::array<Pose, 2> poses, previous;
  std::array<ik::CharacterTargets, 2> targets;
  std::vector<ik::InteractionConstraint> constraints, sticky;
  for (int f = 0; f < frames; ++f) {
    const ScriptSample s = SampleScript(script, f * out.frame_time_s);
    const int w = std::max(0, s.window);
    const double param = script.pump_m > 0 ? s.pump_m / script.pump_m : s.slide;
    const double e = s.envelope;
    const double sep = plan->far_m + (plan->near_m - plan->far_m) * e;
    std::array<Pose, 2> key;
    for (int i = 0; i < 2; ++i) {
      Pose reach;
      ik::BlendPoses(plan->reach[w][0][i], plan->reach[w][1][i], 0.5 * (param + 1), &reach);
      const Pose stance = plan->Stance(i, sep, 0);
      if (plan->open.empty()) {
        ik::BlendPoses(stance, reach, e, &key[i]);
      } else {  // stance -> open arms -> contact
        constexpr double kOpenAt = 0.6;
        const Pose& open = plan->open[w][0][i];
        if (e < kOpenAt) {
          ik::BlendPoses(stance, open, SmoothStep(e / kOpenAt), &key[i]);
        } else {
          ik::BlendPoses(open, reach, SmoothStep((e - kOpenAt) / (1 - kOpenAt)), &key[i]);
        }
      }
      key[i].root_position = stance.root_position;
      FillTargets(*skel[i], ik.direction_set(i), key[i], script.plant_feet, &targets[i]);
    }
    constraints.clear();
    // The key pose already nearly touches at e = 1; the constraints close the last gap and
    // fade in late and softly (a constraint pulls in metres squared: early, it would yank).
    const double ramp = std::pow(SmoothStep((e - 0.8) / 0.2), 3);
    for (int g = 0; g < static_cast<int>(script.goals.size()); ++g) {
      if (ramp <= 0 || !plan->Active(g, s.window) || !script.goals[g].partner_site) continue;
      Eigen::Vector3d tangent;
      const SurfacePoint site = plan->Site(g, param, &tangent);
      MapPatch(plan->patches[g], *plan->surfaces[1 - script.goals[g].actor], script.goals[g].actor,
               site, tangent, o.lift_m, o.contact_weight * ramp, &constraints);
    }
    const size_t num_scripted = constraints.size();

    if (f == 0) poses = key;
    for (int i = 0; i < 2; ++i) {  // scripted joints (spine, fingers) are set, not solved
      for (int j = 0; j < kNumJoints; ++j) {
        if (!ik.options().optimize_joint[i][j])
          poses[i].local_rotations[j] = key[i].local_rotations[j];
      }
    }
    previous = poses;
    int iterations = 0;
    for (int round = 0;; ++round) {
      constraints.resize(num_scripted);
      constraints.insert(constraints.end(), sticky.begin(), sticky.end());
      iterations += ik.Solve(constraints, targets, &poses, &previous).iterations;
      checker.SetPoses(poses);
      Repulsion(checker, *plan, o, &sticky);
      // More rounds while something is clearly inside (a hand arriving fast, say).
      bool inside = false, deep = false;
      for (int i = 0; i < 2; ++i) {
        inside = inside || !checker.Penetrating(i, 0.001).empty();
        deep = deep || !checker.Penetrating(i, 0.004).empty();
      }
      if (!inside || round >= (deep ? 3 * o.repulsion_rounds : o.repulsion_rounds)) break;
    }
    std::vector<ContactRegion> regions;
    for (int g = 0; g < static_cast<int>(script.goals.size()); ++g) {
      if (plan->Active(g, s.window) && script.goals[g].partner_site) {
        regions.push_back({script.goals[g].actor, plan->patches[g].region_vertices});
      }
    }
    for (int i = 0; i < 2; ++i) out.poses[i].push_back(poses[i]);
    out.contact_phase.push_back(s.contact_phase);
    out.contact.push_back(checker.Measure(regions));
    out.ik_iterations.push_back(iterations);
  }
  out.author_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

SceneSummary Summarize(const AuthoredScene& scene) {
  SceneSummary s;
  s.frames = static_cast<int>(scene.contact.size());
  s.author_seconds = scene.author_seconds;
  std::vector<double> pen;
  int touching = 0;
  s.min_contact_distance_m = 1e30;
  for (int f = 0; f < s.frames; ++f) {
    const FrameContact& c = scene.contact[f];
    pen.push_back(c.penetration_m);
    s.max_penetration_m = std::max(s.max_penetration_m, c.penetration_m);
    s.mean_ik_iterations += scene.ik_iterations[f] / static_cast<double>(s.frames);
    if (!scene.contact_phase[f]) continue;
    ++s.contact_phase_frames;
    touching += c.contact_distance_m <= 0.01;
    s.min_contact_distance_m = std::min(s.min_contact_distance_m, c.contact_distance_m);
    s.max_contact_distance_m = std::max(s.max_contact_distance_m, c.contact_distance_m);
  }
  if (s.contact_phase_frames == 0) s.min_contact_distance_m = 0;
  s.contact_fraction = s.contact_phase_frames ? touching / double(s.contact_phase_frames) : 0;
  if (!pen.empty()) {
    std::sort(pen.begin(), pen.end());
    s.p95_penetration_m = pen[std::min(pen.size() - 1, static_cast<size_t>(0.95 * pen.size()))];
  }
  return s;
}

}  // namespace aura::scene
