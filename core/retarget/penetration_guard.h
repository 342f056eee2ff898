// Target-side penetration after a frame's solve. Es (paper eq. 9) holds the targets' skins
// where the source's interaction points put them, but only at the points it constrains (a
// subset of the skin, at most SessionOptions::max_ik_constraints of them) and only in the
// least-squares sense: between and around them a target can sink into a partner of another
// shape (a hug from the average pair onto a short and a thin character: 5 cm deep).
//
// The guard poses both targets' skins at the solved poses, finds each skin vertex deeper than
// a tolerance inside the other target's closed posed skin (pseudo-normal signed distance to
// the posed skin, TriangleTree::SignedDistanceWithin; the report's winding-number check of deep
// verdicts, penetration.h, costs O(#faces) a vertex and is left out), and gives it a
// constraint to the closest point of the partner's skin lifted a little off it. That point is named
// as an aura point (tet, barycentric; skin_face_tets.h), so in the next solve it moves with the
// partner exactly as an interaction point does, and the solve pushes both bodies apart rather than
// one through the other. The constraint is one-sided along the partner's face normal
// (InteractionConstraint::normal): it only pushes the vertex out to that point's level and leaves
// its slide along the skin to Es. Held at the point itself, the guard fought Es's tangential
// pull, and in a pinch (a short forearm between a heavy partner's upper arm and torso) left
// 3.1 cm; one-sided, 1.8 cm.
//
// Model/workspace: the trees are copies of the collision models' rest skin trees, refitted per
// frame; every buffer is sized at construction, so Find allocates nothing.
//
// Units and frames: metres, world frame.
#pragma once

#include <array>
#include <vector>

#include "core/aura/body_parts.h"
#include "core/geometry/triangle_tree.h"
#include "core/ik/ik_types.h"
#include "core/retarget/runtime_character.h"
#include "core/retarget/session_options.h"
#include "core/skinning/skin_weights.h"

namespace aura {

class PenetrationGuard {
 public:
  // Reads the session's penetration_tolerance_m (shallower is contact), guard_lift_m (the
  // constraint's point lies this far outside the partner's skin) and guard_max_per_target.
  PenetrationGuard(const std::array<RuntimeCharacter, 2>& targets, const SessionOptions& options);

  // world_from_rest: both targets' skinning transforms at the solved poses. Poses both skins,
  // refits their trees and appends to *out one constraint (weight `weight`) per penetrating
  // skin vertex (the deepest guard_max_per_target of each target); returns how many.
  // Allocation-free once *out has the capacity of 2 * guard_max_per_target more.
  int Find(const std::array<SkinningTransforms, 2>& world_from_rest, double weight,
           std::vector<ik::InteractionConstraint>* out);

  // After Find: the deepest penetration it found, metres (0 if none beyond the tolerance).
  double max_depth_m() const { return max_depth_m_; }
  // After Find: target i's posed skin.
  const Vertices& skin(int i) const { return skin_[i]; }

 private:
  std::array<RuntimeCharacter, 2> targets_;
  double tolerance_m_;
  double lift_m_;
  int max_per_target_;
  std::array<TriangleTree, 2> trees_;
  std::array<Vertices, 2> skin_;
  // Per target and body part (aura vertex_part), the box of its posed skin vertices.
  std::array<std::array<Eigen::AlignedBox3d, kNumBodyParts>, 2> part_box_;
  // Per skin vertex of each target: signed distance to the partner (kept only when inside
  // beyond the tolerance, else +inf) and its closest partner point.
  std::array<std::vector<double>, 2> depth_m_;
  std::array<std::vector<ClosestPointResult>, 2> closest_;
  std::vector<int> inside_;  // scratch: the penetrating vertices of one target
  double max_depth_m_ = 0;
};

}  // namespace aura
