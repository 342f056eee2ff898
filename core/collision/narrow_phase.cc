#include "core/collision/narrow_phase.h"

#include "core/geometry/tetrahedron.h"

namespace aura {
namespace {

// Half-size of the query box around a point, metres. Tree boxes are exact, so a point on a
// tet's face is already in its box; the pad only covers points that the barycentric
// tolerance accepts just outside the face (1e-9 of a >= 1 mm tet is < 1e-6 m).
constexpr double kQueryPadM = 1e-6;

TetrahedronLocator PosedLocator(const AuraMesh& aura, const PosedCharacter& posed, int t) {
  const Vertices& X = posed.aura_world;
  return TetrahedronLocator(X.row(aura.T(t, 0)).transpose(), X.row(aura.T(t, 1)).transpose(),
                            X.row(aura.T(t, 2)).transpose(), X.row(aura.T(t, 3)).transpose(),
                            kInsideTolerance);
}

}  // namespace

bool BetterHit(const TetHit& candidate, const TetHit& best) {
  if (!best.found()) return true;
  const double c = candidate.barycentric.minCoeff(), b = best.barycentric.minCoeff();
  if (c != b) return c > b;
  return candidate.tet < best.tet;
}

void LocateInPart(const AuraMesh& aura, const PosedCharacter& aura_owner, int part,
                  const Eigen::Vector3d& point_world, TetHit* best) {
  const CollisionPart& cp = aura_owner.collision().parts[part];
  const Eigen::AlignedBox3d query(point_world.array() - kQueryPadM,
                                  point_world.array() + kQueryPadM);
  aura_owner.part_trees[part].ForEachInOverlappingLeaves(query, [&](int item) {
    TetHit hit;
    hit.tet = cp.tets[item];
    if (PosedLocator(aura, aura_owner, hit.tet).Locate(point_world, &hit.barycentric) &&
        BetterHit(hit, *best)) {
      *best = hit;
    }
  });
}

TetHit WalkToPoint(const AuraMesh& aura, const PosedCharacter& aura_owner, int start_tet,
                   const Eigen::Vector3d& point_world, int max_steps, uint16_t part_mask) {
  const TetNeighbors& neighbors = aura_owner.collision().tet_neighbors;
  const Vertices& X = aura_owner.aura_world;
  int t = start_tet;
  for (int step = 0; t >= 0 && (part_mask & (1u << aura.tet_part[t])); ++step) {
    const Eigen::Vector4d b =
        Barycentric(point_world, X.row(aura.T(t, 0)).transpose(), X.row(aura.T(t, 1)).transpose(),
                    X.row(aura.T(t, 2)).transpose(), X.row(aura.T(t, 3)).transpose());
    if (ContainsPoint(b, kInsideTolerance)) return TetHit{t, b};
    // Non-finite coordinates (a degenerate tet) end the walk.
    if (step == max_steps || !b.allFinite()) break;
    int k = 0;
    b.minCoeff(&k);
    t = neighbors(t, k);  // across the face opposite vertex k: the side the point is on
  }
  return TetHit();
}

TetHit LocateInParts(const AuraMesh& aura, const PosedCharacter& aura_owner, uint16_t part_mask,
                     const Eigen::Vector3d& point_world) {
  TetHit best;
  for (int j = 0; j < kNumBodyParts; ++j) {
    if (part_mask & (1u << j)) LocateInPart(aura, aura_owner, j, point_world, &best);
  }
  return best;
}

}  // namespace aura
