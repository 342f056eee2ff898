#include "core/collision/interaction_points.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cassert>
#include <chrono>

namespace aura {
namespace {

using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

// Skin vertices per task: a query costs ~0.2-2 us, so 256 amortises the task overhead.
constexpr int kQueryGrain = 256;

// Narrow phase of one direction: the hit of every skin vertex of `skin_model` against the
// aura parts that the broad phase paired with the vertex's part.
void LocateSkin(const CharacterModel& skin_model, const PosedCharacter& skin_posed,
                const CharacterModel& aura_model, const PosedCharacter& aura_posed,
                const PartPairs& pairs, std::vector<TetHit>* hits) {
  const AuraMesh& skin_aura = skin_model.aura;
  tbb::parallel_for(tbb::blocked_range<int>(0, skin_aura.num_skin_vertices, kQueryGrain),
                    [&](const tbb::blocked_range<int>& range) {
                      for (int v = range.begin(); v < range.end(); ++v) {
                        const uint16_t mask = pairs.aura_parts_of[skin_aura.vertex_part[v]];
                        (*hits)[v] = mask == 0 ? TetHit()
                                               : LocateInParts(aura_model.aura, aura_posed, mask,
                                                               skin_posed.SkinVertex(v));
                      }
                    });
}

int CandidateVertices(const CollisionModel& skin_owner, const PartPairs& pairs) {
  int n = 0;
  for (int i = 0; i < kNumBodyParts; ++i) {
    if (pairs.aura_parts_of[i] != 0)
      n += static_cast<int>(skin_owner.parts[i].skin_vertices.size());
  }
  return n;
}

}  // namespace

CollisionWorkspace::CollisionWorkspace(int max_points) : max_points_(max_points) {
  assert(max_points > 0);
}

void FindInteractionPoints(const CharacterModel& a, const PosedCharacter& pa,
                           const CharacterModel& b, const PosedCharacter& pb,
                           CollisionWorkspace* ws, std::vector<InteractionPoint>* out) {
  const std::array<const CharacterModel*, 2> model = {&a, &b};
  const std::array<const PosedCharacter*, 2> posed = {&pa, &pb};
  CollisionStats& stats = ws->stats;
  stats = CollisionStats();
  stats.pose_s = pa.times.fk_s + pa.times.skinning_s + pa.times.refit_s + pb.times.fk_s +
                 pb.times.skinning_s + pb.times.refit_s;

  const Clock::time_point t0 = Clock::now();
  for (int d = 0; d < 2; ++d) {
    const int partner = 1 - d;
    BroadPhase(model[d]->cylinders, posed[d]->joints, model[partner]->cylinders,
               posed[partner]->joints, &ws->pairs[d]);
    stats.part_pairs[d] = ws->pairs[d].count;
    stats.candidate_vertices[d] = CandidateVertices(posed[d]->collision(), ws->pairs[d]);
  }
  const Clock::time_point t1 = Clock::now();

  for (int d = 0; d < 2; ++d) {
    const int partner = 1 - d;
    std::vector<TetHit>& hits = ws->hits[d];
    // First frame (or new characters) only; afterwards the size already matches.
    if (static_cast<int>(hits.size()) != model[d]->aura.num_skin_vertices) {
      hits.assign(model[d]->aura.num_skin_vertices, TetHit());
    }
    LocateSkin(*model[d], *posed[d], *model[partner], *posed[partner], ws->pairs[d], &hits);
  }
  const Clock::time_point t2 = Clock::now();

  // Compaction in a fixed order (direction, vertex) keeps the output deterministic whatever
  // the parallel schedule, and lets the capacity rule drop a well-defined tail.
  out->clear();
  if (static_cast<int>(out->capacity()) < ws->max_points()) {
    out->reserve(static_cast<std::size_t>(ws->max_points()));
  }
  std::array<std::array<int, kNumBodyParts>, 2> count{};
  for (int d = 0; d < 2; ++d) {
    const AuraMesh& partner_aura = model[1 - d]->aura;
    const std::vector<TetHit>& hits = ws->hits[d];
    for (int v = 0; v < static_cast<int>(hits.size()); ++v) {
      if (!hits[v].found()) continue;
      if (static_cast<int>(out->size()) >= ws->max_points()) {
        ++stats.dropped_points;
        continue;
      }
      InteractionPoint p;
      p.skin_character = d;
      p.skin_vertex = v;
      p.aura_tet = hits[v].tet;
      p.barycentric = hits[v].barycentric;
      p.part = partner_aura.tet_part[p.aura_tet];
      ++count[d][p.part];
      out->push_back(p);
    }
  }
  // Eq. (10), once N_part is known.
  for (InteractionPoint& p : *out) {
    const AuraMesh& partner_aura = model[1 - p.skin_character]->aura;
    const double sd_max =
        posed[1 - p.skin_character]->collision().parts[p.part].max_signed_distance_m;
    double sd = 0;
    for (int k = 0; k < 4; ++k) {
      sd += p.barycentric[k] * partner_aura.rest_signed_distance[partner_aura.T(p.aura_tet, k)];
    }
    // S lies in [0, 1] up to the containment tolerance; clamp so w stays in [0, 1].
    const double s = sd_max > 0 ? std::clamp(sd / sd_max, 0.0, 1.0) : 0.0;
    p.weight = (1.0 - s * s) / count[p.skin_character][p.part];
  }
  stats.num_points = static_cast<int>(out->size());
  const Clock::time_point t3 = Clock::now();
  stats.broad_phase_s = Seconds(t0, t1);
  stats.narrow_phase_s = Seconds(t1, t2);
  stats.output_s = Seconds(t2, t3);
}

Eigen::Vector3d TargetInteractionPoint(const PosedCharacter& partner_target,
                                       const AuraMesh& topology, const InteractionPoint& point) {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int k = 0; k < 4; ++k) {
    p.noalias() += point.barycentric[k] *
                   partner_target.aura_world.row(topology.T(point.aura_tet, k)).transpose();
  }
  return p;
}

}  // namespace aura
