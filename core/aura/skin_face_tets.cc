#include "core/aura/skin_face_tets.h"

#include <algorithm>
#include <cassert>
#include <map>

namespace aura {
std::vector<SkinFaceTet> SkinFaceTets(const AuraMesh& aura, const TriMesh& skin) {
  std::map<FaceKey, int> face_of;
  for (int f = 0; f < skin.F.rows(); ++f)
    face_of[SortedFaceKey(skin.F(f, 0), skin.F(f, 1), skin.F(f, 2))] = f;
  std::vector<SkinFaceTet> out(skin.F.rows());
  for (int t = 0; t < aura.T.rows(); ++t) {
    for (int apex = 0; apex < 4; ++apex) {
      int v[3], n = 0;
      for (int k = 0; k < 4; ++k) {
        if (k != apex) v[n++] = aura.T(t, k);
      }
      if (v[0] >= aura.num_skin_vertices || v[1] >= aura.num_skin_vertices ||
          v[2] >= aura.num_skin_vertices) {
        continue;
      }
      const auto it = face_of.find(SortedFaceKey(v[0], v[1], v[2]));
      if (it == face_of.end()) continue;
      SkinFaceTet& out_face = out[it->second];
      out_face.tet = t;
      out_face.apex = apex;
      for (int c = 0; c < 3; ++c) {
        for (int k = 0; k < 4; ++k) {
          if (aura.T(t, k) == skin.F(it->second, c)) out_face.corner[c] = k;
        }
      }
    }
  }
  assert((aura.pruned_tets > 0 ||
          std::all_of(out.begin(), out.end(), [](const SkinFaceTet& f) { return f.tet >= 0; })) &&
         "every skin face is the inner face of one aura tet");
  return out;
}

AuraPoint AuraPointOnSkinFace(const AuraMesh& aura, const SkinFaceTet& face_tet,
                              const Eigen::Vector3d& face_barycentric, double lift_m) {
  AuraPoint out;
  out.tet = face_tet.tet;
  if (out.tet < 0) return out;  // a face of a pruned gap
  const double d = aura.rest_signed_distance[aura.T(face_tet.tet, face_tet.apex)];
  const double s = d > 1e-6 ? std::clamp(lift_m / d, 0.0, 0.9) : 0.0;
  for (int c = 0; c < 3; ++c) out.barycentric[face_tet.corner[c]] = (1 - s) * face_barycentric[c];
  out.barycentric[face_tet.apex] = s;
  return out;
}

}  // namespace aura
