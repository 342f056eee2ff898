#include "core/collision/posed_character.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cassert>
#include <chrono>

namespace aura {
namespace {

using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

// Vertices per task: LBS costs ~40 ns a vertex, so 1024 keeps the task overhead (~1 us)
// small while still splitting a 20k-vertex aura across the cores.
constexpr int kSkinGrain = 1024;

}  // namespace

PosedCharacter::PosedCharacter(CollisionModelPtr collision) : collision_(std::move(collision)) {
  assert(collision_ && "PosedCharacter: null collision model");
  aura_world.setZero(collision_->num_aura_vertices, 3);
  for (int p = 0; p < kNumBodyParts; ++p) {
    const CollisionPart& part = collision_->parts[p];
    part_tet_boxes[p].assign(part.tets.size(), Eigen::AlignedBox3d());
    part_trees[p] = part.rest_tree;  // the topology, copied once; refitted every frame
  }
}

void PoseCharacter(const CharacterModel& model, const Pose& pose, PosedCharacter* posed) {
  const AuraMesh& aura = model.aura;
  assert(aura.NumVertices() == posed->collision().num_aura_vertices &&
         aura.NumTets() == posed->collision().num_tets &&
         "PoseCharacter: workspace built for another character");
  const Clock::time_point t0 = Clock::now();
  ForwardKinematics(model.body.skeleton, pose, &posed->joints);
  ComputeSkinningTransforms(model.body.skeleton, posed->joints, &posed->world_from_rest);
  const Clock::time_point t1 = Clock::now();

  // Paper eq. (1), the loop of SkinVertices (linear_blend.h) over a range of rows: that
  // function takes whole matrices, and we need row ranges for the parallel split.
  const SkinningTransforms& xf = posed->world_from_rest;
  Vertices& out = posed->aura_world;
  tbb::parallel_for(tbb::blocked_range<int>(0, aura.NumVertices(), kSkinGrain),
                    [&](const tbb::blocked_range<int>& range) {
                      for (int v = range.begin(); v < range.end(); ++v) {
                        const Eigen::Vector3d x = aura.V.row(v).transpose();
                        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
                        for (int k = 0; k < SkinWeights::kMaxInfluences; ++k) {
                          const double w = aura.weights.weights(v, k);
                          if (w == 0) break;  // sorted decreasing: the rest are zero too
                          sum.noalias() += w * (xf[aura.weights.joints(v, k)] * x);
                        }
                        out.row(v) = sum.transpose();
                      }
                    });
  const Clock::time_point t2 = Clock::now();

  // One task per part: the 16 refits are independent, and a tet's box only needs its four
  // posed vertices.
  tbb::parallel_for(0, kNumBodyParts, [&](int p) {
    const CollisionPart& part = posed->collision().parts[p];
    std::vector<Eigen::AlignedBox3d>& boxes = posed->part_tet_boxes[p];
    for (std::size_t k = 0; k < part.tets.size(); ++k) {
      const int t = part.tets[k];
      Eigen::AlignedBox3d box;
      for (int c = 0; c < 4; ++c) box.extend(out.row(aura.T(t, c)).transpose());
      boxes[k] = box;
    }
    posed->part_trees[p].Refit(boxes);  // copy-assigns into the tree's equal-sized buffer
  });
  const Clock::time_point t3 = Clock::now();
  posed->times = {Seconds(t0, t1), Seconds(t1, t2), Seconds(t2, t3)};
}

}  // namespace aura
