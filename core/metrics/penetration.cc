#include "core/metrics/penetration.h"

#include <cstddef>

namespace aura::metrics {

double MaxDepth(std::span<const double> signed_distances, int* vertex) {
  double depth = 0.0;
  int deepest = -1;
  for (std::size_t i = 0; i < signed_distances.size(); ++i) {
    if (-signed_distances[i] > depth) {
      depth = -signed_distances[i];
      deepest = static_cast<int>(i);
    }
  }
  if (vertex != nullptr) *vertex = deepest;
  return depth;
}

PenetrationResult PenetrationFromDistances(const PairDistances& distances) {
  PenetrationResult result;
  result.a_in_b_m = MaxDepth(distances.a_to_b, &result.a_vertex);
  result.b_in_a_m = MaxDepth(distances.b_to_a, &result.b_vertex);
  return result;
}

PenetrationResult MeasurePenetration(PosedSkin* a, PosedSkin* b, PairDistances* scratch) {
  ComputePairDistances(a, b, /*margin=*/0.0, scratch);
  return PenetrationFromDistances(*scratch);
}

}  // namespace aura::metrics
