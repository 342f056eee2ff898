#include "core/ik/energy_interaction.h"

namespace aura::ik {
namespace {

void SkinPoint(const IkCharacter& ch, int vertex, BlendedPoint* out) {
  out->Clear();
  const Eigen::Vector3d rest = ch.skin_rest.row(vertex).transpose();
  for (int k = 0; k < SkinWeights::kMaxInfluences; ++k) {
    out->Add(ch.skin_weights.joints(vertex, k), ch.skin_weights.weights(vertex, k), rest);
  }
}

void TetPoint(const IkCharacter& ch, int tet, const Eigen::Vector4d& bary, BlendedPoint* out) {
  out->Clear();
  for (int m = 0; m < 4; ++m) {
    const int v = ch.aura_tets(tet, m);
    const Eigen::Vector3d rest = ch.aura_rest.row(v).transpose();
    for (int k = 0; k < SkinWeights::kMaxInfluences; ++k) {
      out->Add(ch.aura_weights.joints(v, k), bary(m) * ch.aura_weights.weights(v, k), rest);
    }
  }
}

}  // namespace

double AddInteractionEnergy(const EnergyContext& ctx,
                            std::span<const InteractionConstraint> constraints, double lambda) {
  if (lambda == 0) return 0;
  double total = 0;
  for (const InteractionConstraint& c : constraints) {
    const int self = c.character;
    const int partner = 1 - self;
    SkinPoint(*ctx.character[self], c.skin_vertex, ctx.point_a);
    TetPoint(*ctx.character[partner], c.partner_tet, c.barycentric, ctx.point_b);
    Eigen::Vector3d r;
    ctx.row->Clear();
    if (ctx.with_jacobian()) {
      const Eigen::Vector3d p = ctx.point_jacobian->AppendPoint(
          *ctx.point_b, *ctx.kin[partner], ctx.cols(partner), 1.0, ctx.row);
      const Eigen::Vector3d x = ctx.point_jacobian->AppendPoint(
          *ctx.point_a, *ctx.kin[self], ctx.cols(self), -1.0, ctx.row);
      r = p - x;
    } else {
      r = ctx.point_b->Position(*ctx.kin[partner]) - ctx.point_a->Position(*ctx.kin[self]);
    }
    total += ctx.ne->Add(r, lambda * kPositionEnergyScale * c.weight, *ctx.row);
  }
  return total;
}

Eigen::Vector3d InteractionResidual(const EnergyContext& ctx, const InteractionConstraint& c) {
  SkinPoint(*ctx.character[c.character], c.skin_vertex, ctx.point_a);
  TetPoint(*ctx.character[1 - c.character], c.partner_tet, c.barycentric, ctx.point_b);
  return ctx.point_b->Position(*ctx.kin[1 - c.character]) -
         ctx.point_a->Position(*ctx.kin[c.character]);
}

bool ValidateConstraints(const IkCharacter& a, const IkCharacter& b,
                         std::span<const InteractionConstraint> constraints) {
  const IkCharacter* ch[2] = {&a, &b};
  for (const InteractionConstraint& c : constraints) {
    if (c.character != 0 && c.character != 1) return false;
    const IkCharacter& self = *ch[c.character];
    const IkCharacter& partner = *ch[1 - c.character];
    if (c.skin_vertex < 0 || c.skin_vertex >= self.skin_rest.rows()) return false;
    if (c.skin_vertex >= self.skin_weights.NumVertices()) return false;
    if (c.partner_tet < 0 || c.partner_tet >= partner.aura_tets.rows()) return false;
    for (int m = 0; m < 4; ++m) {
      const int v = partner.aura_tets(c.partner_tet, m);
      if (v < 0 || v >= partner.aura_rest.rows() || v >= partner.aura_weights.NumVertices())
        return false;
    }
    if (!(c.weight >= 0)) return false;
  }
  return true;
}

}  // namespace aura::ik
