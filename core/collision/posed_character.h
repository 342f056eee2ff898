// The per-stream, per-character workspace of the run-time stage (paper section 5.1, "When the
// poses of the source characters are updated, their skin meshes and aura meshes are deformed
// using a skinning method"): joint frames, skinning matrices, the posed aura (whose first rows
// are the posed skin) and the per-part tet AABB trees refitted to it.
//
// Model/workspace split: the CharacterModel and CollisionModel are shared and immutable; a
// PosedCharacter belongs to one stream and is sized once, at construction, so PoseCharacter
// allocates nothing (tested with Eigen's malloc guard and a counting operator new).
//
// Lazy posing: the frame path needs only the aura parts that the broad phase pairs and the
// skin vertices it locates (a hand on a shoulder: two or three of the 16 parts), so it calls
// PoseJoints, then PoseParts for what the collision needs; PoseCharacter poses everything.
// posed_parts and skin_posed say which rows of aura_world are current.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <span>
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

  // Per part: the part's tree (a copy of rest_tree; item k is CollisionPart::tets[k]),
  // refitted to the posed tets' boxes.
  std::array<AabbTree, kNumBodyParts> part_trees;

  // Bit j: part j's aura vertices (CollisionPart::aura_vertices) are posed and its tree is
  // refitted, for the joints above. skin_posed: every skin row is posed.
  uint16_t posed_parts = 0;
  bool skin_posed = false;

  PoseTimes times;

 private:
  friend void PoseJoints(const CharacterModel&, const Pose&, PosedCharacter*);
  friend void PoseParts(const CharacterModel&, uint16_t, std::span<const int>, PosedCharacter*);
  friend void PoseRemainder(const CharacterModel&, PosedCharacter*);
  CollisionModelPtr collision_;
  // PoseParts' rows to skin, and the pose (frame) each row was last skinned for.
  std::vector<int> rows_;
  std::vector<uint32_t> row_frame_;
  uint32_t frame_ = 0;
};

inline constexpr uint16_t kAllParts = 0xFFFF;
static_assert(kNumBodyParts == 16, "kAllParts has one bit per part");

// Forward kinematics and skinning matrices of `pose` (root position in metres, world frame;
// rotations as in skeleton.h); no vertex is posed yet. Allocation-free.
void PoseJoints(const CharacterModel& model, const Pose& pose, PosedCharacter* posed);

// After PoseJoints: skins the aura vertices of the parts in `part_mask` that are not posed yet
// and refits their trees, and skins the skin rows `skin_vertices` (each row at most once per
// pose, whichever call asks first). Parallel with oneTBB; allocation-free.
void PoseParts(const CharacterModel& model, uint16_t part_mask,
               std::span<const int> skin_vertices, PosedCharacter* posed);

// After PoseJoints (and any PoseParts): poses every row and part not posed yet, so the whole
// aura and skin are current. Allocation-free.
void PoseRemainder(const CharacterModel& model, PosedCharacter* posed);

// Poses all of `model` (whose collision data `posed` was built with): FK -> skinning
// matrices -> LBS of the whole aura (paper eq. 1, parallel over vertices with oneTBB) -> every
// part's tet boxes and tree refit (parallel over parts). Allocation-free.
void PoseCharacter(const CharacterModel& model, const Pose& pose, PosedCharacter* posed);

}  // namespace aura
