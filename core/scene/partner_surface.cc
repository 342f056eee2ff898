#include "core/scene/partner_surface.h"

#include <algorithm>

namespace aura::scene {
namespace {

using V3 = Eigen::Vector3d;

}  // namespace

PartnerSurface::PartnerSurface(const CharacterModel& model)
    : model_(model),
      rest_tree_(model.body.skin),
      normals_(VertexNormals(model.body.skin)),
      face_tets_(SkinFaceTets(model.aura, model.body.skin)) {}

SurfacePoint PartnerSurface::OnFace(int face, const V3& face_bary, double lift_m) const {
  const AuraPoint p = AuraPointOnSkinFace(model_.aura, face_tets_[face], face_bary, lift_m);
  SurfacePoint out;
  out.tet = p.tet;
  out.barycentric = p.barycentric;
  const TriMesh& skin = model_.body.skin;
  V3 normal = V3::Zero();
  for (int c = 0; c < 3; ++c) {
    out.rest_point += face_bary[c] * skin.V.row(skin.F(face, c)).transpose();
    normal += face_bary[c] * normals_.row(skin.F(face, c)).transpose();
  }
  out.rest_normal = normal.normalized();
  return out;
}

SurfacePoint PartnerSurface::Project(const V3& p_rest, double lift_m) const {
  const ClosestPointResult c = rest_tree_.ClosestPoint(p_rest);
  return OnFace(c.face, c.barycentric, lift_m);
}

Eigen::Matrix3d SiteFrame(const V3& normal, const V3& tangent) {
  V3 t1 = tangent - tangent.dot(normal) * normal;
  if (t1.norm() < 1e-6) t1 = normal.unitOrthogonal();
  t1.normalize();
  Eigen::Matrix3d f;
  f.col(0) = t1;
  f.col(1) = (-normal).cross(t1);
  f.col(2) = -normal;
  return f;
}

void MapPatch(const HandPatch& patch, const PartnerSurface& surface, int actor,
              const SurfacePoint& site, const V3& tangent_rest, double lift_m, double weight,
              std::vector<ik::InteractionConstraint>* out) {
  const Eigen::Matrix3d frame = SiteFrame(site.rest_normal, tangent_rest);
  for (size_t k = 0; k < patch.vertices.size(); ++k) {
    const V3 q =
        site.rest_point + patch.offsets[k].x() * frame.col(0) + patch.offsets[k].y() * frame.col(1);
    const SurfacePoint p = k == 0 ? site : surface.Project(q, lift_m);
    if (p.tet < 0) continue;  // a pruned gap of the partner's aura (aura_prune.h)
    ik::InteractionConstraint c;
    c.character = actor;
    c.skin_vertex = patch.vertices[k];
    c.partner_tet = p.tet;
    c.barycentric = p.barycentric;
    c.weight = weight;
    out->push_back(c);
  }
}

}  // namespace aura::scene
