// Contact preservation (the report's `contact_preservation`): of the skin vertices that
// touch the partner in the SOURCE pair, the fraction whose same-index vertex in the TARGET pair
// still touches the other target. All characters share one skin topology, so vertex i is the
// same body location on every character.
//
// "Touches" is signed distance <= threshold: a vertex inside the partner counts as in contact
// (the source captures themselves interpenetrate slightly; penetration is reported on its own).
#pragma once

#include "core/metrics/posed_skin.h"

namespace aura::metrics {

struct ContactThresholds {
  double source_m = 0.01;  // a source vertex within 1 cm of the partner's skin is a contact
  double target_m = 0.02;  // that contact is kept if the target vertex is within 2 cm
};

// Counts for one frame (summed over frames, preserved / source_contacts is the run's figure:
// frames with many contacts weigh more, as each contact vertex counts once per frame).
struct ContactCounts {
  int source_contacts = 0;  // vertices of A near B plus vertices of B near A, source pair
  int preserved = 0;        // of those, the ones whose target vertex is near the other target
  // preserved / source_contacts; 1 when there is no contact to preserve (callers that report
  // should say "no contacts" instead: see RetargetReport).
  double fraction() const {
    return source_contacts > 0 ? static_cast<double>(preserved) / source_contacts : 1.0;
  }
  ContactCounts& operator+=(const ContactCounts& o) {
    source_contacts += o.source_contacts;
    preserved += o.preserved;
    return *this;
  }
};

// From distances already computed for this frame: source with margin >= thresholds.source_m,
// target with margin >= thresholds.target_m (asserted), same vertex counts (asserted).
ContactCounts CountPreservedContacts(const PairDistances& source, const PairDistances& target,
                                     const ContactThresholds& thresholds = {});

// Convenience for callers without distances: computes both pairs' distances into the scratch
// buffers (allocation-free after the first frame). All four skins posed (Update) this frame.
ContactCounts MeasureContactPreservation(PosedSkin* source_a, PosedSkin* source_b,
                                         PosedSkin* target_a, PosedSkin* target_b,
                                         const ContactThresholds& thresholds,
                                         PairDistances* source_scratch,
                                         PairDistances* target_scratch);

}  // namespace aura::metrics
