// The 16 body parts of the aura mesh (paper section 4, "Bounding geometry"; Fig. 5) and their
// bounding cylinders for the broad-phase collision test (paper section 5.1).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/aura/aura_mesh.h"
#include "core/skeleton/skeleton.h"

namespace aura {

inline constexpr int kNumBodyParts = 16;
enum BodyPart : uint8_t {
  kPartPelvis = 0, kPartSpine, kPartChest, kPartHead,
  kPartLeftUpperArm, kPartRightUpperArm, kPartLeftForearm, kPartRightForearm,
  kPartLeftHand, kPartRightHand, kPartLeftThigh, kPartRightThigh,
  kPartLeftShin, kPartRightShin, kPartLeftFoot, kPartRightFoot,
};

// Joint -> part: pelvis; spine1, spine2 -> spine (lower torso); spine3 and the collars ->
// chest; neck, head -> head; shoulder -> upper arm; elbow -> forearm; wrist and all fingers ->
// hand; hip -> thigh; knee -> shin; ankle and toes -> foot.
BodyPart PartOfJoint(int joint);

// The bone a part moves with: its cylinder lives in `joint`'s frame, with its axis from that
// joint toward `child` (rest direction).
struct PartBone {
  int joint;
  int child;
};
PartBone BoneOfPart(int part);

// Per vertex: the part of its dominant joint (largest skin weight), as in the paper.
std::vector<uint8_t> VertexParts(const SkinWeights& weights);
// Per tet: the part held by most of its four vertices; a tie (2-2, or 1-1-1-1, ...) goes to
// the tied part of the tet's first vertex in T order that belongs to a tied part. Stable and
// independent of part numbering.
std::vector<uint8_t> TetParts(const Tetrahedra& T, const std::vector<uint8_t>& vertex_part);

// A finite cylinder rigidly attached to a joint frame. The bone frame of `joint` is the
// JointTransforms frame (world_from_bone = world_rotation[joint], world_position[joint]),
// parallel to the character frame at rest. All lengths in metres.
struct BoneCylinder {
  int joint = 0;
  Eigen::Vector3d axis_origin_bone = Eigen::Vector3d::Zero();          // bone frame
  Eigen::Vector3d axis_dir_bone = Eigen::Vector3d::UnitY();             // unit, bone frame
  double radius_m = 0;
  double min_t_m = 0, max_t_m = 0;  // extent along the axis from axis_origin_bone

  // Is the world point inside the cylinder placed by the joints' world transforms?
  bool Contains(const Eigen::Vector3d& point_world, const JointTransforms& joints) const;
};

struct PartCylinders {
  std::array<BoneCylinder, kNumBodyParts> inner;  // around the part's skin vertices
  std::array<BoneCylinder, kNumBodyParts> outer;  // around all its aura vertices
};

// Cylinders around each part of a character's aura (aura.V: rest, character frame, matching
// `skeleton`; aura.weights and aura.vertex_part filled) that hold the LBS-deformed vertices in
// every pose of `poses` (and the rest pose), enlarged in radius by margin_m + relative_margin
// x radius and at each end by margin_m + relative_margin x length. The poses are a sample: a
// vertex blended across a joint reaches a little farther in unsampled combinations of joint
// angles, by an amount that grows with its distance from the bone (the 0.12 m shell of a
// heavy torso more than a finger), hence the part of the margin proportional to the size.
// With 96 poses, 0.03 m + 10% held every skin and aura vertex of every built-in cast
// character in 100 held-out poses (tests/aura/body_cylinders_test.cc).
PartCylinders ComputePartCylinders(const Skeleton& skeleton, const AuraMesh& aura,
                                   const std::vector<Pose>& poses, double margin_m = 0.03,
                                   double relative_margin = 0.1);

}  // namespace aura
