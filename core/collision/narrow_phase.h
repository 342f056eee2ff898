// Narrow phase of paper section 5.1: which tet of the partner's posed aura holds a skin
// vertex. Per aura part, the refitted AABB tree of its tets (PosedCharacter::part_trees)
// yields the tets whose boxes hold the point; each is tested exactly with barycentric
// coordinates (paper eq. 6: p = sum b_k x_k, sum b_k = 1).
//
// Containment tolerance: a point is inside a tet when every barycentric coordinate is
// >= -kInsideTolerance (dimensionless, i.e. about 1e-9 of the tet's size: roundoff only).
// Points on a face, edge or vertex are therefore inside, and a point on a face shared by two
// tets is inside both.
//
// Several tets can hold a point: neighbours sharing the face it lies on, and tets that LBS
// made overlap (skinning does not keep a tet mesh embedded). The rule: the tet whose smallest
// barycentric coordinate is largest (the point is deepest inside it, far from its faces) wins;
// a tie goes to the lower tet index. It is independent of part and traversal order.
//
// Temporal coherence: a skin vertex moves little between frames, so each vertex that was in a
// tet last frame first walks from that tet towards its new position (WalkToPoint: a few
// point-in-tet tests), and only the vertices whose walk fails query the trees. A point deep in
// the interaction space lies in dozens of overlapping tet boxes of several parts, so a query
// there costs hundreds of node visits and ~40 point-in-tet tests. A walked vertex keeps the tet the walk reached even where overlapping tets also hold
// it: a hysteresis rule (a point stays in the tet it was in rather than jumping to the deepest
// one), just as exact, and steadier from frame to frame.
//
// What is missed: the aura is a shell whose inner hole is the body, so a skin vertex that
// penetrates the partner's skin is inside no aura tet and yields no interaction point. Tets
// that skinning inverted are still tested (Barycentric does not depend on orientation);
// degenerate (zero-volume) ones give non-finite coordinates and never contain a point.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "core/aura/aura_mesh.h"
#include "core/collision/posed_character.h"

namespace aura {

inline constexpr double kInsideTolerance = 1e-9;

// A point located in a tet of the aura: tet index into aura.T and barycentric coordinates in
// the order of aura.T's row (sum 1).
struct TetHit {
  int tet = -1;
  Eigen::Vector4d barycentric = Eigen::Vector4d::Zero();
  bool found() const { return tet >= 0; }
};

// True if `candidate` beats `best` by the rule above (a missing `best` always loses).
bool BetterHit(const TetHit& candidate, const TetHit& best);

// Updates `best` with the tet of aura part `part` of `aura_owner` (posed, its trees refitted)
// that holds `point_world` (metres, world frame), if it beats `best`. `aura` is the owner's
// model mesh (T). Allocation-free and safe to call concurrently on a const workspace.
void LocateInPart(const AuraMesh& aura, const PosedCharacter& aura_owner, int part,
                  const Eigen::Vector3d& point_world, TetHit* best);

// The best hit over every part whose bit is set in `part_mask` (bit j: part j).
TetHit LocateInParts(const AuraMesh& aura, const PosedCharacter& aura_owner, uint16_t part_mask,
                     const Eigen::Vector3d& point_world);

// The longest walk WalkToPoint takes before giving up (steps across faces): a skin vertex
// moves up to a few centimetres a frame relative to the partner, a few tets of the aura;
// past that a query is cheaper than walking on.
inline constexpr int kMaxWalkSteps = 16;

// Walks the aura of `aura_owner` (posed) from `start_tet` towards `point_world` (metres,
// world frame) across the face whose barycentric coordinate is most negative, through
// `aura_owner.collision().tet_neighbors`, for at most `max_steps` steps, only through tets of
// the parts in `part_mask` (bit j: part j; those must be posed). Returns the first tet that
// holds the point (tolerance as above), or a not-found hit when the walk leaves the mesh (the
// point left the interaction space there, or the way is around the body) or those parts, or
// runs out of steps. Allocation-free.
TetHit WalkToPoint(const AuraMesh& aura, const PosedCharacter& aura_owner, int start_tet,
                   const Eigen::Vector3d& point_world, int max_steps = kMaxWalkSteps,
                   uint16_t part_mask = kAllParts);

}  // namespace aura
