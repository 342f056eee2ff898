#include "core/collision/posed_character.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cassert>
#include <chrono>

#include "core/skinning/linear_blend.h"

namespace aura {
namespace {

using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

// Vertices per task: LBS costs ~40 ns a vertex, so 1024 keeps the task overhead (~1 us)
// small while still splitting a 20k-vertex aura across the cores.
constexpr int kSkinGrain = 1024;

// Paper eq. (1) for one aura row.
inline Eigen::Vector3d SkinRow(const AuraMesh& aura, const SkinningTransforms& xf, int v) {
  return SkinVertex(aura.weights, xf, aura.V, v);
}

// Tree refit of the parts in `mask`, one task per part: the refits are independent. Leaf
// boxes come straight from their tets' distinct posed vertices; no per-tet box is stored,
// since the narrow phase tests the tets of a leaf exactly anyway, and writing and re-reading
// a box per tet was most of the refit's cost.
void RefitParts(uint16_t mask, PosedCharacter* posed) {
  tbb::parallel_for(0, kNumBodyParts, [&](int p) {
    if (!(mask & (1u << p))) return;
    const CollisionPart& part = posed->collision().parts[p];
    const Vertices& X = posed->aura_world;
    posed->part_trees[p].RefitFromLeaves([&](int node, Eigen::AlignedBox3d* box) {
      const int end = part.leaf_vertex_offsets[node + 1];
      int i = part.leaf_vertex_offsets[node];
      box->min() = box->max() = X.row(part.leaf_vertices[i]).transpose();
      for (++i; i < end; ++i) box->extend(X.row(part.leaf_vertices[i]).transpose());
    });
  });
}

}  // namespace

PosedCharacter::PosedCharacter(CollisionModelPtr collision) : collision_(std::move(collision)) {
  assert(collision_ && "PosedCharacter: null collision model");
  aura_world.setZero(collision_->num_aura_vertices, 3);
  for (int p = 0; p < kNumBodyParts; ++p) {
    part_trees[p] = collision_->parts[p].rest_tree;  // the topology, copied once; refitted every frame
  }
  rows_.reserve(collision_->num_aura_vertices);
  row_frame_.assign(collision_->num_aura_vertices, 0);
}

void PoseJoints(const CharacterModel& model, const Pose& pose, PosedCharacter* posed) {
  const Clock::time_point t0 = Clock::now();
  ForwardKinematics(model.body.skeleton, pose, &posed->joints);
  ComputeSkinningTransforms(model.body.skeleton, posed->joints, &posed->world_from_rest);
  posed->posed_parts = 0;
  posed->skin_posed = false;
  if (++posed->frame_ == 0) {  // wrapped: forget every row's frame
    std::fill(posed->row_frame_.begin(), posed->row_frame_.end(), 0);
    posed->frame_ = 1;
  }
  posed->times = {Seconds(t0, Clock::now()), 0, 0};
}

void PoseParts(const CharacterModel& model, uint16_t part_mask,
               std::span<const int> skin_vertices, PosedCharacter* posed) {
  const AuraMesh& aura = model.aura;
  const Clock::time_point t0 = Clock::now();
  const uint16_t new_parts = part_mask & static_cast<uint16_t>(~posed->posed_parts);
  // The rows to skin, each once: parts share their border vertices.
  std::vector<int>& rows = posed->rows_;
  std::vector<uint32_t>& row_frame = posed->row_frame_;
  const uint32_t frame = posed->frame_;
  rows.clear();
  const auto want = [&](int v) {
    if (row_frame[v] == frame) return;
    row_frame[v] = frame;
    rows.push_back(v);
  };
  for (int p = 0; p < kNumBodyParts; ++p) {
    if (new_parts & (1u << p)) {
      for (int v : posed->collision().parts[p].aura_vertices) want(v);
    }
  }
  if (!posed->skin_posed) {
    for (int v : skin_vertices) want(v);
  }
  const SkinningTransforms& xf = posed->world_from_rest;
  Vertices& out = posed->aura_world;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, rows.size(), kSkinGrain),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t i = range.begin(); i < range.end(); ++i) {
                        out.row(rows[i]) = SkinRow(aura, xf, rows[i]).transpose();
                      }
                    });
  const Clock::time_point t1 = Clock::now();
  if (new_parts != 0) RefitParts(new_parts, posed);
  posed->posed_parts |= new_parts;
  posed->times.skinning_s += Seconds(t0, t1);
  posed->times.refit_s += Seconds(t1, Clock::now());
}

void PoseRemainder(const CharacterModel& model, PosedCharacter* posed) {
  const AuraMesh& aura = model.aura;
  const Clock::time_point t0 = Clock::now();
  const SkinningTransforms& xf = posed->world_from_rest;
  const std::vector<uint32_t>& row_frame = posed->row_frame_;
  const uint32_t frame = posed->frame_;
  Vertices& out = posed->aura_world;
  tbb::parallel_for(tbb::blocked_range<int>(0, aura.NumVertices(), kSkinGrain),
                    [&](const tbb::blocked_range<int>& range) {
                      for (int v = range.begin(); v < range.end(); ++v) {
                        if (row_frame[v] != frame) out.row(v) = SkinRow(aura, xf, v).transpose();
                      }
                    });
  const Clock::time_point t1 = Clock::now();
  RefitParts(static_cast<uint16_t>(~posed->posed_parts), posed);
  posed->posed_parts = kAllParts;
  posed->skin_posed = true;
  posed->times.skinning_s += Seconds(t0, t1);
  posed->times.refit_s += Seconds(t1, Clock::now());
}

void PoseCharacter(const CharacterModel& model, const Pose& pose, PosedCharacter* posed) {
  assert(model.aura.NumVertices() == posed->collision().num_aura_vertices &&
         model.aura.NumTets() == posed->collision().num_tets &&
         "PoseCharacter: workspace built for another character");
  PoseJoints(model, pose, posed);  // no row is posed for this pose yet: PoseRemainder does all
  PoseRemainder(model, posed);
}

}  // namespace aura
