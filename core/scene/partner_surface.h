// Contact-point pickers on the partner's side: points of a character's skin named the way the
// IK's interaction constraints name them, a (tet, barycentric) point of its aura (paper eqs.
// 6-7), so they move with the partner's skinned aura. A skin triangle is the inner face of
// exactly one aura tet (aura_mesh.h); a point on it is that tet with barycentric weight 0 on
// the tet's fourth vertex, or, lifted off the skin by h, weight h / d4 there (d4 the fourth
// vertex's rest distance from the skin).
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "core/aura/skin_face_tets.h"
#include "core/character/character_model.h"
#include "core/geometry/triangle_tree.h"
#include "core/ik/ik_types.h"
#include "core/scene/hand_regions.h"

namespace aura::scene {

struct SurfacePoint {
  int tet = -1;
  Eigen::Vector4d barycentric = Eigen::Vector4d::Zero();   // order of aura.T's row
  Eigen::Vector3d rest_point = Eigen::Vector3d::Zero();    // on the rest skin, character frame
  Eigen::Vector3d rest_normal = Eigen::Vector3d::UnitZ();  // interpolated vertex normal, unit
};

// Model data of one character for picking: rest-skin tree, skin face -> aura tet, normals.
class PartnerSurface {
 public:
  explicit PartnerSurface(const CharacterModel& model);

  // The rest-skin point closest to p (rest frame, metres), lifted lift_m off the skin.
  SurfacePoint Project(const Eigen::Vector3d& p_rest, double lift_m) const;
  // The point with barycentric coordinates `face_bary` on skin face `face`, lifted lift_m.
  SurfacePoint OnFace(int face, const Eigen::Vector3d& face_bary, double lift_m) const;

  const CharacterModel& model() const { return model_; }

 private:
  const CharacterModel& model_;
  TriangleTree rest_tree_;
  Vertices normals_;
  std::vector<SkinFaceTet> face_tets_;  // per skin face
};

// The patch laid on `surface` around site point `site_rest` (partner rest frame): the contact
// frame's t1 along `tangent_rest` projected on the tangent plane, c against the surface
// normal; each patch vertex goes to the projection of site + a T1 + b T2. Appends one
// constraint per patch vertex for character `actor` (0 = A) with `weight`.
void MapPatch(const HandPatch& patch, const PartnerSurface& surface, int actor,
              const SurfacePoint& site, const Eigen::Vector3d& tangent_rest, double lift_m,
              double weight, std::vector<ik::InteractionConstraint>* out);

// Tangent frame (T1, T2, -N as columns: the image of the contact frame) at a site.
Eigen::Matrix3d SiteFrame(const Eigen::Vector3d& normal, const Eigen::Vector3d& tangent);

}  // namespace aura::scene
