#include "core/ik/energy_direction.h"

namespace aura::ik {

double AddDirectionEnergy(const EnergyContext& ctx, const std::array<DirectionSet, 2>& sets,
                          const std::array<const DirectionTargets*, 2>& targets, double lambda) {
  if (lambda == 0) return 0;
  double total = 0;
  for (int c = 0; c < 2; ++c) {
    const DirectionSet& set = sets[c];
    const CharacterKinematics& kin = *ctx.kin[c];
    for (int i = 0; i < set.size; ++i) {
      const DirectionEntry& e = set.entries[i];
      if (e.alpha == 0) continue;
      const Eigen::Vector3d d = kin.joints.world_rotation[e.frame_joint] * e.local;
      ctx.row->Clear();
      if (ctx.with_jacobian()) {
        PointJacobian::AppendAxis(e.frame_joint, d, kin, ctx.cols(c), 1.0, ctx.row);
      }
      total += ctx.ne->Add(d - targets[c]->d[i], lambda * e.alpha, *ctx.row);
    }
  }
  return total;
}

}  // namespace aura::ik
