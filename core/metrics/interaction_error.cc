#include "core/metrics/interaction_error.h"

#include <cassert>

namespace aura::metrics {

void InteractionErrorAccumulator::AddFrame(std::span<const WeightedError> points) {
  for (const WeightedError& p : points) {
    assert(p.weight >= 0.0 && p.error_m >= 0.0 && "interaction error: negative weight or error");
    const double cm = 100.0 * p.error_m;
    weighted_sum_cm_ += p.weight * cm;
    weight_sum_ += p.weight;
    errors_cm_.Add(cm);
  }
}

double InteractionErrorAccumulator::WeightedMeanCm() const {
  return weight_sum_ > 0.0 ? weighted_sum_cm_ / weight_sum_ : 0.0;
}

double InteractionErrorAccumulator::P95Cm() const { return errors_cm_.Percentile(0.95); }

}  // namespace aura::metrics
