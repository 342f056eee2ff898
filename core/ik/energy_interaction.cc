#include "core/ik/energy_interaction.h"

#include <cmath>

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

// A one-sided constraint (InteractionConstraint::normal): r = P (p_t - x) with P = n n^T
// while x is below p_t along n, else nothing. Its Jacobian P (dp_t - dx) is not isotropic, so
// it bypasses the moments and goes to NormalEquations::Add in full (general blocks).
double AddOneSided(const EnergyContext& ctx, const PointInfluences& tet,
                   const PointInfluences& skin, const InteractionConstraint& c, double w) {
  const int self = c.character;
  const int partner = 1 - self;
  const Eigen::Vector3d p = tet.Position(*ctx.kin[partner]);
  const Eigen::Vector3d x = skin.Position(*ctx.kin[self]);
  const double below = c.normal.dot(x - p);
  if (below >= 0) return 0;
  const Eigen::Vector3d r = -below * c.normal;
  if (ctx.with_jacobian()) {
    ctx.point_jacobian->AppendPoint(tet, *ctx.kin[partner], ctx.cols(partner), 1.0, ctx.row);
    ctx.point_jacobian->AppendPoint(skin, *ctx.kin[self], ctx.cols(self), -1.0, ctx.row);
    const Eigen::Matrix3d projection = c.normal * c.normal.transpose();
    SparseRow3& row = *ctx.row;
    for (int k = 0; k < row.size; ++k) {
      row.general[k] = projection * row.Dense(k);
      row.kind[k] = SparseRow3::kGeneral;
      row.rigid[k] = false;
    }
  }
  return ctx.ne->Add(r, w, *ctx.row);
}

}  // namespace

ConstraintPoints::ConstraintPoints() {
  // A skin point has at most 4 influences, a tet point at most 16.
  constexpr int kEntries =
      kReservedConstraints * (SkinWeights::kMaxInfluences + BlendedPoint::kMaxJoints);
  joint_.reserve(kEntries);
  weight_.reserve(kEntries);
  weighted_rest_.reserve(kEntries);
  offsets_.reserve(2 * kReservedConstraints + 1);
}

void ConstraintPoints::Append(const BlendedPoint& p) {
  for (int i = 0; i < p.size; ++i) {
    joint_.push_back(p.joint[i]);
    weight_.push_back(p.weight[i]);
    weighted_rest_.push_back(p.weighted_rest[i]);
  }
  offsets_.push_back(static_cast<int>(joint_.size()));
}

void ConstraintPoints::Build(const std::array<const IkCharacter*, 2>& characters,
                             std::span<const InteractionConstraint> constraints) {
  joint_.clear();
  weight_.clear();
  weighted_rest_.clear();
  offsets_.assign(1, 0);
  for (const InteractionConstraint& c : constraints) {
    SkinPoint(*characters[c.character], c.skin_vertex, &scratch_);
    Append(scratch_);
    TetPoint(*characters[1 - c.character], c.partner_tet, c.barycentric, &scratch_);
    Append(scratch_);
  }
}

double AddInteractionEnergy(const EnergyContext& ctx,
                            std::span<const InteractionConstraint> constraints, double lambda) {
  if (lambda == 0) return 0;
  const ConstraintPoints& points = *ctx.constraint_points;
  double total = 0;
  std::array<RigidChain, 2> chains;
  for (int i = 0; i < static_cast<int>(constraints.size()); ++i) {
    const InteractionConstraint& c = constraints[i];
    const int self = c.character;
    const int partner = 1 - self;
    const double w = lambda * kPositionEnergyScale * c.weight;
    Eigen::Vector3d r;
    ctx.row->Clear();
    if (c.one_sided()) {
      total += AddOneSided(ctx, points.tet(i), points.skin(i), c, w);
      continue;
    }
    if (ctx.with_jacobian()) {
      const Eigen::Vector3d p = ctx.point_jacobian->AppendPoint(
          points.tet(i), *ctx.kin[partner], ctx.cols(partner), 1.0, ctx.row, &chains[partner]);
      const Eigen::Vector3d x = ctx.point_jacobian->AppendPoint(
          points.skin(i), *ctx.kin[self], ctx.cols(self), -1.0, ctx.row, &chains[self]);
      r = p - x;
      ctx.moments->Add(w, chains);
    } else {
      r = points.tet(i).Position(*ctx.kin[partner]) - points.skin(i).Position(*ctx.kin[self]);
    }
    total += ctx.ne->Add(r, w, *ctx.row);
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
    if (c.one_sided() && std::abs(c.normal.norm() - 1) > 1e-6) return false;
  }
  return true;
}

}  // namespace aura::ik
