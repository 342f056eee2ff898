#include "core/scene/partner_surface.h"

#include <algorithm>
#include <cassert>
#include <unordered_map>

namespace aura::scene {
namespace {

using V3 = Eigen::Vector3d;

uint64_t FaceKey(int a, int b, int c) {
  int v[3] = {a, b, c};
  std::sort(v, v + 3);
  return (static_cast<uint64_t>(v[0]) << 42) | (static_cast<uint64_t>(v[1]) << 21) |
         static_cast<uint64_t>(v[2]);
}

}  // namespace

PartnerSurface::PartnerSurface(const CharacterModel& model)
    : model_(model), rest_tree_(model.body.skin), normals_(VertexNormals(model.body.skin)) {
  const AuraMesh& aura = model.aura;
  const TriMesh& skin = model.body.skin;
  std::unordered_map<uint64_t, int> face_of;
  face_of.reserve(skin.F.rows() * 2);
  for (int f = 0; f < skin.F.rows(); ++f)
    face_of[FaceKey(skin.F(f, 0), skin.F(f, 1), skin.F(f, 2))] = f;
  face_tet_.assign(skin.F.rows(), -1);
  face_corner_.assign(skin.F.rows(), -1);
  face_slots_.assign(skin.F.rows(), Eigen::Vector3i::Zero());
  for (int t = 0; t < aura.T.rows(); ++t) {
    for (int skip = 0; skip < 4; ++skip) {
      int v[3], n = 0;
      for (int k = 0; k < 4; ++k) {
        if (k != skip) v[n++] = aura.T(t, k);
      }
      if (v[0] >= aura.num_skin_vertices || v[1] >= aura.num_skin_vertices ||
          v[2] >= aura.num_skin_vertices) {
        continue;
      }
      const auto it = face_of.find(FaceKey(v[0], v[1], v[2]));
      if (it == face_of.end()) continue;
      const int f = it->second;
      face_tet_[f] = t;
      face_corner_[f] = skip;
      for (int c = 0; c < 3; ++c) {
        for (int k = 0; k < 4; ++k) {
          if (aura.T(t, k) == skin.F(f, c)) face_slots_[f][c] = k;
        }
      }
    }
  }
}

SurfacePoint PartnerSurface::OnFace(int face, const V3& face_bary, double lift_m) const {
  SurfacePoint out;
  const TriMesh& skin = model_.body.skin;
  out.tet = face_tet_[face];
  assert(out.tet >= 0 && "every skin face is the inner face of one aura tet");
  const int fourth = model_.aura.T(out.tet, face_corner_[face]);
  const double d4 = model_.aura.rest_signed_distance[fourth];
  const double s = d4 > 1e-6 ? std::clamp(lift_m / d4, 0.0, 0.9) : 0.0;
  V3 normal = V3::Zero();
  for (int c = 0; c < 3; ++c) {
    out.barycentric[face_slots_[face][c]] = (1 - s) * face_bary[c];
    out.rest_point += face_bary[c] * skin.V.row(skin.F(face, c)).transpose();
    normal += face_bary[c] * normals_.row(skin.F(face, c)).transpose();
  }
  out.barycentric[face_corner_[face]] = s;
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
