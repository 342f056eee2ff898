// The contact checker: how close the contacting skin regions are and how deep either body
// passes into the other, measured without the aura mesh: signed distance of every skin vertex
// to the partner's posed closed skin (TriangleTree built on the rest skin, refitted per pose).
//
// Units and frames: metres, world frame. Signed distance is negative inside the partner.
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <span>
#include <vector>

#include "core/collision/posed_character.h"
#include "core/geometry/triangle_tree.h"
#include "core/retarget/runtime_character.h"

namespace aura::scene {

// Skin vertices of `actor` that should touch the partner during the contact phase.
struct ContactRegion {
  int actor = 0;
  std::vector<int> vertices;
};

struct FrameContact {
  // Per region: min over its vertices of max(0, signed distance to the partner's skin).
  std::vector<double> region_distance_m;
  double contact_distance_m = 0;  // max over the regions (every region must touch)
  double penetration_m = 0;       // deepest skin vertex of either actor inside the other
};

// A skin vertex inside the partner, with the closest point on the partner's posed skin.
struct Penetration {
  int vertex = 0;
  double depth_m = 0;  // > 0
  int partner_face = 0;
  Eigen::Vector3d face_barycentric = Eigen::Vector3d::Zero();
};

class ContactChecker {
 public:
  explicit ContactChecker(const std::array<RuntimeCharacter, 2>& actors);

  // Poses both actors (FK + LBS), refits both skin trees and measures every skin vertex of
  // each actor near the partner (inside its posed box grown by 5 cm; others count as far).
  void SetPoses(const std::array<Pose, 2>& poses);

  FrameContact Measure(std::span<const ContactRegion> regions) const;
  // The vertices of `actor` deeper than min_depth_m inside the partner, deepest first.
  std::vector<Penetration> Penetrating(int actor, double min_depth_m) const;
  // Signed distance of actor's skin vertex v to the partner's skin (+inf if far).
  double SignedDistance(int actor, int v) const { return sd_[actor][v]; }

  const PosedCharacter& posed(int actor) const { return *posed_[actor]; }
  const TriangleTree& skin_tree(int actor) const { return *trees_[actor]; }

 private:
  std::array<RuntimeCharacter, 2> actors_;
  std::array<std::unique_ptr<PosedCharacter>, 2> posed_;
  std::array<std::unique_ptr<TriangleTree>, 2> trees_;
  std::array<Vertices, 2> skin_world_;
  std::array<std::vector<double>, 2> sd_;
  std::array<std::vector<ClosestPointResult>, 2> closest_;
};

}  // namespace aura::scene
