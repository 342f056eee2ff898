// One frame's skin measurements of a retargeting run in a single pass per pair: penetration of
// the target pair and of the source pair, and contact preservation from source to target.
// The source pair's distances (margin: the source contact threshold) give both the source
// penetration and the source contacts; the target pair's (margin: the target contact
// threshold) give the target penetration and which contacts survive. Four directional passes
// per frame, each parallel over vertices.
#pragma once

#include <array>

#include "core/metrics/contact_preservation.h"
#include "core/metrics/penetration.h"
#include "core/metrics/posed_skin.h"

namespace aura::metrics {

struct SkinFrameFigures {
  PenetrationResult target_penetration;  // target A vs target B, metres
  PenetrationResult source_penetration;  // source A vs source B, metres (the reference)
  ContactCounts contacts;                // source contacts and how many the targets keep
};

// Model (four skin topologies and their trees) plus workspace (distance buffers): one per
// stream. All four skins share one vertex order (the shared skin topology); only the source
// and target skins of the same pair member must have equal vertex counts (asserted by the
// contact count).
class SkinMeter {
 public:
  SkinMeter(const TriMesh& source_a, const TriMesh& source_b, const TriMesh& target_a,
            const TriMesh& target_b, const ContactThresholds& thresholds = {});

  // Posed world-frame vertices (metres) of the four skins this frame. Refits the trees and
  // measures; allocation-free after the first frame.
  SkinFrameFigures Measure(const Vertices& source_a, const Vertices& source_b,
                           const Vertices& target_a, const Vertices& target_b);

  // The posed skins after the last Measure (index 0, 1: source A, B; 2, 3: target A, B).
  const PosedSkin& skin(int i) const { return skins_[i]; }
  const PairDistances& source_distances() const { return source_; }
  const PairDistances& target_distances() const { return target_; }

 private:
  std::array<PosedSkin, 4> skins_;
  ContactThresholds thresholds_;
  PairDistances source_, target_;
};

}  // namespace aura::metrics
