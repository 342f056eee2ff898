// The per-stream, per-character workspace of the run-time stage (paper section 5.1, "When the
// poses of the source characters are updated, their skin meshes and aura meshes are deformed
// using a skinning method"): joint frames, skinning matrices, the posed aura (whose first rows
// are the posed skin) and the per-part tet AABB trees refitted to it.
//
// Model/workspace split: the CharacterModel and CollisionModel are shared and immutable; a
// PosedCharacter belongs to one stream and is sized once, at construction, so PoseCharacter
// allocates nothing (tested with Eigen's malloc guard and a counting operator new).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "core/character/character_model.h"
#include "core/collision/collision_model.h"
#include "core/geometry/aabb_tree.h"
#include "core/skeleton/skeleton.h"

namespace aura {

// Wall time of the last PoseCharacter call, seconds.
struct PoseTimes {
  double fk_s = 0;        // forward kinematics + skinning matrices
  double skinning_s = 0;  // LBS of the aura (and thereby the skin)
  double refit_s = 0;     // tet boxes + AABB refit of all parts
};

class PosedCharacter {
 public:
  // `collision` must be BuildCollisionModel(model) of the model this workspace will be
  // posed with. Allocates every buffer (posed vertices, per-part boxes, tree copies).
  explicit PosedCharacter(CollisionModelPtr collision);

  const CollisionModel& collision() const { return *collision_; }

  // World frames of the joints (FK), paper eq. (1)'s T_i(q).
  JointTransforms joints;
  // world_from_rest_j = T_j(q) T_j(0)^-1.
  SkinningTransforms world_from_rest;
  // #V_aura x 3 posed aura vertices, metres, world frame. Rows [0, num_skin_vertices) are the
  // posed skin: the aura's skin rows have exactly the skin's rest positions and weights, so
  // skinning the aura once produces the skin for free (skinning both would redo those rows).
  Vertices aura_world;
  // The posed skin: a view of the first num_skin_vertices rows of aura_world.
  auto skin_world() const { return aura_world.topRows(collision_->num_skin_vertices); }
  Eigen::Vector3d SkinVertex(int v) const { return aura_world.row(v).transpose(); }

  // Per part: posed box of each tet of CollisionPart::tets (same order), and the part's tree
  // (a copy of rest_tree, refitted to those boxes).
  std::array<std::vector<Eigen::AlignedBox3d>, kNumBodyParts> part_tet_boxes;
  std::array<AabbTree, kNumBodyParts> part_trees;

  PoseTimes times;

 private:
  CollisionModelPtr collision_;
};

// Poses `model` (whose collision data `posed` was built with): FK -> skinning matrices -> LBS
// of the aura (paper eq. 1, parallel over vertices with oneTBB) -> per-part tet boxes and
// tree refit (parallel over parts). Allocation-free. `pose`: root position in metres, world
// frame; rotations as in skeleton.h.
void PoseCharacter(const CharacterModel& model, const Pose& pose, PosedCharacter* posed);

}  // namespace aura
