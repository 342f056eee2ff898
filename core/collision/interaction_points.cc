#include "core/collision/interaction_points.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <bit>
#include <cassert>
#include <chrono>
#include <functional>

namespace aura {
namespace {

using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

// Skin vertices per task: a query costs ~0.2-2 us, so 256 amortises the task overhead.
constexpr int kQueryGrain = 256;

// Narrow phase of one direction by point queries: the hit of every candidate skin vertex of
// `skin_model` against the aura parts that the broad phase paired with the vertex's part.
void LocateSkinByQueries(const CharacterModel& skin_model, const PosedCharacter& skin_posed,
                         const CharacterModel& aura_model, const PosedCharacter& aura_posed,
                         const PartPairs& pairs, const std::vector<int>& candidates,
                         std::vector<TetHit>* hits) {
  const AuraMesh& skin_aura = skin_model.aura;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, candidates.size(), kQueryGrain),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t i = range.begin(); i < range.end(); ++i) {
                        const int v = candidates[i];
                        const uint16_t mask = pairs.aura_parts_of[skin_aura.vertex_part[v]];
                        (*hits)[v] = LocateInParts(aura_model.aura, aura_posed, mask,
                                                   skin_posed.SkinVertex(v));
                      }
                    });
}

// Walks each candidate skin vertex with a tet last frame from that tet (narrow_phase.h) and
// stores the hits it finds; returns how many.
// The walk stays in the aura parts the broad phase paired with the vertex's part, as the
// queries do (and only those are posed).
int WalkFromPreviousTets(const CharacterModel& skin_model, const PosedCharacter& skin_posed,
                         const AuraMesh& aura, const PosedCharacter& aura_posed,
                         const PartPairs& pairs, const std::vector<int>& candidates,
                         const std::vector<int>& previous_tet, std::vector<TetHit>* hits) {
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, candidates.size(), kQueryGrain), 0,
      [&](const tbb::blocked_range<std::size_t>& range, int walked) {
        for (std::size_t i = range.begin(); i < range.end(); ++i) {
          const int v = candidates[i];
          if (previous_tet[v] < 0) continue;
          const uint16_t mask = pairs.aura_parts_of[skin_model.aura.vertex_part[v]];
          const TetHit hit = WalkToPoint(aura, aura_posed, previous_tet[v],
                                         skin_posed.SkinVertex(v), kMaxWalkSteps, mask);
          if (hit.found()) {
            (*hits)[v] = hit;
            ++walked;
          }
        }
        return walked;
      },
      std::plus<int>());
}

// The query vertices whose part has any aura part to meet, by part then vertex (allocates
// nothing once `out` has reached the skin's size).
void CollectCandidates(const QueryVertices& query, const PartPairs& pairs, std::vector<int>* out) {
  out->clear();
  for (int i = 0; i < kNumBodyParts; ++i) {
    if (pairs.aura_parts_of[i] == 0) continue;
    const std::vector<int>& vertices = query.parts[i];
    out->insert(out->end(), vertices.begin(), vertices.end());
  }
}

}  // namespace

const char* InteractionFalloffName(InteractionFalloff falloff) {
  return falloff == InteractionFalloff::kPaper ? "paper" : "contact";
}

bool ParseInteractionFalloff(const std::string& name, InteractionFalloff* falloff) {
  for (InteractionFalloff f : {InteractionFalloff::kPaper, InteractionFalloff::kContact}) {
    if (name == InteractionFalloffName(f)) {
      *falloff = f;
      return true;
    }
  }
  return false;
}

double InteractionFalloffWeight(InteractionFalloff falloff, double s) {
  if (falloff == InteractionFalloff::kPaper) return 1.0 - s * s;
  const double near = (1.0 - s) * (1.0 - s);
  return near * near;
}

CollisionWorkspace::CollisionWorkspace(int max_points, bool temporal_coherence,
                                       InteractionFalloff falloff)
    : max_points_(max_points), temporal_coherence_(temporal_coherence), falloff_(falloff) {
  assert(max_points > 0);
}

void CollisionWorkspace::Reset() {
  for (std::vector<TetHit>& h : hits) std::fill(h.begin(), h.end(), TetHit());
}

void FindInteractionPoints(const CharacterModel& a, PosedCharacter* pa, const CharacterModel& b,
                           PosedCharacter* pb, CollisionWorkspace* ws,
                           std::vector<InteractionPoint>* out) {
  const std::array<const CharacterModel*, 2> model = {&a, &b};
  const std::array<PosedCharacter*, 2> posed = {pa, pb};
  CollisionStats& stats = ws->stats;
  stats = CollisionStats();

  const Clock::time_point t0 = Clock::now();
  for (int d = 0; d < 2; ++d) {
    const int partner = 1 - d;
    BroadPhase(model[d]->cylinders, posed[d]->joints, model[partner]->cylinders,
               posed[partner]->joints, &ws->pairs[d]);
    stats.part_pairs[d] = ws->pairs[d].count;
    const int num_skin = model[d]->aura.num_skin_vertices;
    // First frame (or new characters) only; afterwards the sizes already match.
    if (static_cast<int>(ws->hits[d].size()) != num_skin) {
      ws->hits[d].assign(num_skin, TetHit());
      ws->previous_tet[d].assign(num_skin, -1);
      ws->candidates[d].reserve(num_skin);
      ws->unplaced[d].reserve(num_skin);
    }
    const QueryVertices& query =
        ws->query_vertices[d] ? *ws->query_vertices[d] : *posed[d]->collision().query_vertices;
    CollectCandidates(query, ws->pairs[d], &ws->candidates[d]);
    stats.candidate_vertices[d] = static_cast<int>(ws->candidates[d].size());
  }
  const Clock::time_point t_broad = Clock::now();

  // What the narrow phase reads of each character: the aura parts paired with the partner's
  // skin, and its own candidate skin vertices (a no-op where PoseCharacter posed it all).
  for (int c = 0; c < 2; ++c) {
    uint16_t parts = 0;
    for (uint16_t mask : ws->pairs[1 - c].aura_parts_of) parts |= mask;
    PoseParts(*model[c], parts, ws->candidates[c], posed[c]);
    stats.posed_parts[c] = std::popcount(posed[c]->posed_parts);
  }
  for (const PosedCharacter* p : posed) {
    stats.pose_s += p->times.fk_s + p->times.skinning_s + p->times.refit_s;
  }
  const Clock::time_point t1 = Clock::now();

  for (int d = 0; d < 2; ++d) {
    std::vector<TetHit>& hits = ws->hits[d];
    for (std::size_t v = 0; v < hits.size(); ++v) {
      ws->previous_tet[d][v] = hits[v].tet;
      hits[v] = TetHit();
    }
    if (ws->temporal_coherence()) {
      stats.walked_points += WalkFromPreviousTets(*model[d], *posed[d], model[1 - d]->aura,
                                                  *posed[1 - d], ws->pairs[d], ws->candidates[d],
                                                  ws->previous_tet[d], &hits);
    }
    ws->unplaced[d].clear();
    for (int v : ws->candidates[d]) {
      if (!hits[v].found()) ws->unplaced[d].push_back(v);
    }
  }
  for (int d = 0; d < 2; ++d) {
    LocateSkinByQueries(*model[d], *posed[d], *model[1 - d], *posed[1 - d], ws->pairs[d],
                        ws->unplaced[d], &ws->hits[d]);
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
    p.weight = InteractionFalloffWeight(ws->falloff(), s) / count[p.skin_character][p.part];
  }
  stats.num_points = static_cast<int>(out->size());
  const Clock::time_point t3 = Clock::now();
  stats.broad_phase_s = Seconds(t0, t_broad);
  stats.lazy_pose_s = Seconds(t_broad, t1);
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
