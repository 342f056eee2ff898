#include "core/ik/energy_position.h"

namespace aura::ik {

double AddRootEnergy(const EnergyContext& ctx,
                     const std::array<const CharacterTargets*, 2>& targets, double lambda) {
  if (lambda == 0) return 0;
  double total = 0;
  for (int c = 0; c < 2; ++c) {
    ctx.row->Clear();
    const int col = ctx.cols(c).translation;
    if (ctx.with_jacobian() && col >= 0) ctx.row->PushIdentity(col, 1.0);
    const Eigen::Vector3d r = ctx.kin[c]->joints.world_position[kPelvis] -
                              targets[c]->root_position;
    total += ctx.ne->Add(r, lambda * kPositionEnergyScale, *ctx.row);
  }
  return total;
}

double AddContactEnergy(const EnergyContext& ctx,
                        const std::array<const CharacterTargets*, 2>& targets, double lambda) {
  if (lambda == 0) return 0;
  double total = 0;
  for (int c = 0; c < 2; ++c) {
    const CharacterTargets& t = *targets[c];
    const Skeleton& skeleton = ctx.character[c]->skeleton;
    for (int i = 0; i < t.num_positions; ++i) {
      const PositionTarget& target = t.positions[i];
      if (target.weight == 0) continue;
      const int j = target.joint;
      ctx.row->Clear();
      Eigen::Vector3d g = ctx.kin[c]->joints.world_position[j];
      if (ctx.with_jacobian()) {
        ctx.point_a->Clear();
        ctx.point_a->Add(j, 1.0, skeleton.rest_positions.row(j).transpose());
        g = ctx.point_jacobian->AppendPoint(ctx.point_a->view(), *ctx.kin[c], ctx.cols(c), 1.0,
                                            ctx.row);
      }
      total += ctx.ne->Add(g - target.position, lambda * kPositionEnergyScale * target.weight,
                           *ctx.row);
    }
  }
  return total;
}

}  // namespace aura::ik
