// Source interaction points (paper section 5.1) and their targets (section 5.2, eq. 7): every
// skin vertex of one character that lies inside a tet of the other's posed aura, with the tet,
// its barycentric coordinates (eq. 6) and the weight of eq. (10) for the IK's E_s (eq. 9).
//
// Per frame: PoseJoints (or PoseCharacter) both characters, then FindInteractionPoints, which
// poses the parts it reads (posed_character.h) after the broad phase. Both directions are
// found (A's skin in B's aura, B's skin in A's aura). Each skin vertex gives at most one point
// (narrow_phase.h's rules pick one tet: the walk from the vertex's tet of the previous frame
// when it succeeds, else the deepest over all candidate parts); skin vertices inside the
// partner's skin (penetration) are in no aura tet and give none.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "core/character/character_model.h"
#include "core/collision/broad_phase.h"
#include "core/collision/narrow_phase.h"
#include "core/collision/posed_character.h"

namespace aura {

struct InteractionPoint {
  int skin_character = 0;  // 0: a skin vertex of `a` in b's aura; 1: of `b` in a's aura
  int skin_vertex = 0;     // index into that character's skin (= its aura's first rows)
  int aura_tet = 0;        // tet of the PARTNER's aura (row of aura.T; same in every member
                           // of the family, which is what makes eq. 7 possible)
  Eigen::Vector4d barycentric = Eigen::Vector4d::Zero();  // eq. (6), order of aura.T's row
  int part = 0;  // body part (sub-mesh) of aura_tet in the partner's aura
  // Eq. (10): w = f(S) / N_part, S = SD(t) / SD_max(part), SD(t) the barycentric
  // interpolation of the partner's rest_signed_distance, SD_max the largest over the
  // sub-mesh, N_part the number of points kept this frame in that sub-mesh, f the
  // workspace's InteractionFalloff. In [0, 1].
  double weight = 0;
};

// How the weight of eq. (10) falls off with a point's relative depth S in the partner's aura.
enum class InteractionFalloff {
  kPaper,  // f(S) = 1 - S^2, the paper's
  // f(S) = (1 - S)^4: contacts dominate. The paper's profile gives a point halfway out
  // through the aura 0.75 of a contact's weight, so the back of a fist, a few centimetres
  // from the partner, holds the fist's front off the partner's skin as firmly as the contact
  // pulls it on; here that point gets 0.06.
  kContact,
};
const char* InteractionFalloffName(InteractionFalloff falloff);
bool ParseInteractionFalloff(const std::string& name, InteractionFalloff* falloff);
double InteractionFalloffWeight(InteractionFalloff falloff, double s);

// Default capacity: the interaction points of a full embrace of two 7k-vertex skins stay
// well below this (every skin vertex of both characters would be 14k).
inline constexpr int kDefaultMaxInteractionPoints = 16384;

struct CollisionStats {
  double pose_s = 0;       // posing both characters this frame (FK + skinning + refit), as
                           // recorded in their PoseTimes, lazy posing included
  double lazy_pose_s = 0;  // of which the posing FindInteractionPoints did (PoseParts)
  double broad_phase_s = 0;         // both directions
  double narrow_phase_s = 0;        // both directions: walks, tree queries, point-in-tet tests
  double output_s = 0;              // compaction into `out` and the eq. (10) weights
  std::array<int, 2> part_pairs{};  // per direction, pairs passing the broad phase
  std::array<int, 2> candidate_vertices{};  // per direction, skin vertices that can be hit
  std::array<int, 2> posed_parts{};         // per character, aura parts posed after the call
  int walked_points = 0;  // points found by walking from their previous tet
  int num_points = 0;     // points written to `out`
  int dropped_points = 0;                   // points found beyond max_points (not written)
};

// Per-stream buffers of FindInteractionPoints; one per pair of characters being analysed,
// which sees their frames in order (each frame's hits start the next frame's walks).
class CollisionWorkspace {
 public:
  // `temporal_coherence`: walk from each vertex's previous tet first (narrow_phase.h); off,
  // every frame is located from scratch by tree queries. `falloff`: eq. (10)'s profile.
  explicit CollisionWorkspace(int max_points = kDefaultMaxInteractionPoints,
                              bool temporal_coherence = true,
                              InteractionFalloff falloff = InteractionFalloff::kContact);
  int max_points() const { return max_points_; }
  bool temporal_coherence() const { return temporal_coherence_; }
  InteractionFalloff falloff() const { return falloff_; }

  // Forgets the previous frame (a new clip, a jump in time): the next frame is located from
  // scratch. Allocation-free.
  void Reset();

  // [d]: direction d, i.e. the skin of character d against the aura of the other.
  std::array<PartPairs, 2> pairs;
  // [d][v]: the hit of skin vertex v of character d this frame, and its tet last frame (-1:
  // none); sized on the first frame.
  std::array<std::vector<TetHit>, 2> hits;
  std::array<std::vector<int>, 2> previous_tet;
  // [d]: the skin vertices of character d that are located (collision_model.h); null: its
  // collision model's own. A session sets them once, at its spacing.
  std::array<QueryVerticesPtr, 2> query_vertices;
  // [d]: those of the query vertices of character d whose part the broad phase paired with
  // any aura part (the only ones that can be hit), and those of them that the walks did not
  // place (they query the trees).
  std::array<std::vector<int>, 2> candidates;
  std::array<std::vector<int>, 2> unplaced;
  CollisionStats stats;

 private:
  int max_points_;
  bool temporal_coherence_;
  InteractionFalloff falloff_;
};

// Fills `out` with the interaction points of the posed characters (pa, pb: PoseJoints or
// PoseCharacter of a, b this frame; the parts the narrow phase reads are posed here), direction
// 0 first, then by increasing skin vertex. Allocation-free after the first frame: `out` is
// reserved to max_points once and never grows; points past that are dropped from the end of
// that order (counted in stats.dropped_points), and N_part counts only the points kept.
// `ws->stats` is overwritten.
void FindInteractionPoints(const CharacterModel& a, PosedCharacter* pa, const CharacterModel& b,
                           PosedCharacter* pb, CollisionWorkspace* ws,
                           std::vector<InteractionPoint>* out);

// Paper eq. (7): p_t = sum_k b_k x*_k, the point with the same tet and barycentric
// coordinates in `partner_target`'s posed aura (metres, world frame). `topology`: the
// partner's aura (any member of the family: only T is read).
Eigen::Vector3d TargetInteractionPoint(const PosedCharacter& partner_target,
                                       const AuraMesh& topology, const InteractionPoint& point);

}  // namespace aura
