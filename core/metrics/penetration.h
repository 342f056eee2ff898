// Skin interpenetration of two posed characters, measured WITHOUT the aura mesh (the report's
// `penetration_cm`, retarget_report.h): the depth of a skin vertex of one character inside the
// other character's closed posed skin is minus its signed distance to that skin (pseudo-normal
// sign, exact for closed manifolds; see TriangleTree::SignedDistance). A posed skin is not always
// one: linear blend skinning folds it through itself at a bent, twisted waist, where the
// pseudo-normal sign is wrong, so verdicts deeper than 2 mm are confirmed with the generalized
// winding number (TriangleTree::SignedDistanceOfPosedSkin).
//
// Only vertices are tested, so a partner's thin part passing between vertices (a finger
// through a coarse arm) is missed; at skin resolutions of about 1 cm this bounds the error by
// the edge length.
#pragma once

#include <span>

#include "core/metrics/posed_skin.h"

namespace aura::metrics {

struct PenetrationResult {
  double a_in_b_m = 0.0;  // deepest vertex of A inside B's skin, metres, >= 0
  double b_in_a_m = 0.0;  // deepest vertex of B inside A's skin, metres, >= 0
  int a_vertex = -1;      // which vertex of A (-1 if none is inside)
  int b_vertex = -1;      // which vertex of B (-1 if none is inside)
  // The report's figure: the max over both directions, metres, >= 0.
  double max_depth_m() const { return a_in_b_m > b_in_a_m ? a_in_b_m : b_in_a_m; }
};

// Deepest penetration in one list of signed distances (metres, negative inside): max(0,
// -min d). *vertex receives its index, or -1 when nothing is inside.
double MaxDepth(std::span<const double> signed_distances, int* vertex = nullptr);

// From already computed distances (any margin >= 0: the inside values are always exact).
PenetrationResult PenetrationFromDistances(const PairDistances& distances);

// Both directions for one frame. a, b: posed (Update called this frame; trees are refitted
// here if needed). scratch: reused buffers (allocation-free after the first frame), computed
// with margin 0, which prefilters every vertex outside the partner's bounding box.
PenetrationResult MeasurePenetration(PosedSkin* a, PosedSkin* b, PairDistances* scratch);

}  // namespace aura::metrics
