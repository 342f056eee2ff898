// Contact-point pickers on the reaching side: the skin vertices of a palm or of the front of
// a fist, and their layout in the region's contact frame, so scene_author can map the patch
// onto a partner's surface (partner_surface.h) and place the hand analytically.
//
// Frames: a hand's "wrist frame" is the wrist joint's frame, whose axes are the world axes at
// rest (skeleton.h); offsets below are in it, metres. The contact frame (t1, t2, c) is
// right-handed: c is the region's outward normal (palm: the palm normal n of HandFrameOf;
// fist: the finger axis u, as the curled fingers' backs face forward), t1 the first tangent
// (palm: u, the fingers; fist: n, the palm normal).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/character/character_model.h"
#include "core/scene/scene_script.h"
#include "core/skeleton/skeleton.h"

namespace aura::scene {

struct HandPatch {
  bool left = false;
  HandRegion region = HandRegion::kPalm;
  // Constraint vertices (skin indices), the centre first, at most kMaxPatchVertices.
  std::vector<int> vertices;
  // Per constraint vertex: (t1, t2) coordinates relative to the centre, metres.
  std::vector<Eigen::Vector2d> offsets;
  // The contact-check region: every vertex of the region's surface (superset of vertices).
  std::vector<int> region_vertices;
  // Columns t1, t2, c in the wrist frame.
  Eigen::Matrix3d contact_frame = Eigen::Matrix3d::Identity();
  // The centre vertex's offset from the wrist joint in the wrist frame, under `hand_pose`.
  Eigen::Vector3d centre_offset = Eigen::Vector3d::Zero();
};

inline constexpr int kMaxPatchVertices = 12;

// Picks the patch of `model`'s `left` hand for `region`, with the fingers as in `hand_pose`
// (only its finger rotations matter; e.g. CurlFingers for a fist). Deterministic.
HandPatch PickHandPatch(const CharacterModel& model, bool left, HandRegion region,
                        const Pose& hand_pose);

// Area-weighted vertex normals of a closed mesh (unit, outward for an outward mesh).
Vertices VertexNormals(const TriMesh& mesh);

// Position of skin vertex v under the skinning transforms (paper eq. 1), world frame.
Eigen::Vector3d SkinnedVertex(const CharacterModel& model,
                              const SkinningTransforms& world_from_rest, int v);

}  // namespace aura::scene
