#include "core/metrics/contact_preservation.h"

#include <cassert>
#include <vector>

namespace aura::metrics {
namespace {

void CountOneDirection(const std::vector<double>& source, const std::vector<double>& target,
                       const ContactThresholds& thresholds, ContactCounts* counts) {
  assert(source.size() == target.size() && "contacts: source and target skins differ in size");
  for (std::size_t i = 0; i < source.size(); ++i) {
    if (source[i] > thresholds.source_m) continue;  // kFar compares greater too
    ++counts->source_contacts;
    if (target[i] <= thresholds.target_m) ++counts->preserved;
  }
}

}  // namespace

ContactCounts CountPreservedContacts(const PairDistances& source, const PairDistances& target,
                                     const ContactThresholds& thresholds) {
  assert(source.margin >= thresholds.source_m && "contacts: source distances cut off too early");
  assert(target.margin >= thresholds.target_m && "contacts: target distances cut off too early");
  ContactCounts counts;
  CountOneDirection(source.a_to_b, target.a_to_b, thresholds, &counts);
  CountOneDirection(source.b_to_a, target.b_to_a, thresholds, &counts);
  return counts;
}

ContactCounts MeasureContactPreservation(PosedSkin* source_a, PosedSkin* source_b,
                                         PosedSkin* target_a, PosedSkin* target_b,
                                         const ContactThresholds& thresholds,
                                         PairDistances* source_scratch,
                                         PairDistances* target_scratch) {
  ComputePairDistances(source_a, source_b, thresholds.source_m, source_scratch);
  ComputePairDistances(target_a, target_b, thresholds.target_m, target_scratch);
  return CountPreservedContacts(*source_scratch, *target_scratch, thresholds);
}

}  // namespace aura::metrics
