// Interaction error (the report's `interaction_error_cm`): how far each target
// interaction point x_i ended from the point p_t,i the aura mesh asked for (paper eq. 9, the
// residual of Es after the solve), over all interaction points of all frames.
#pragma once

#include <cstddef>
#include <span>

#include "core/metrics/timing.h"

namespace aura::metrics {

// One interaction point of one frame.
struct WeightedError {
  double weight = 0.0;   // w_i of paper eq. 10 (any non-negative scale; only ratios matter)
  double error_m = 0.0;  // |p_t,i - x_i|, metres, world frame
};

class InteractionErrorAccumulator {
 public:
  // Adds one frame's points (any count, including none).
  void AddFrame(std::span<const WeightedError> points);

  // sum w_i e_i / sum w_i over every point of every frame, centimetres; 0 without weight.
  // Frames with more interaction points weigh more, as each point counts once.
  double WeightedMeanCm() const;
  // 95th percentile of e_i, centimetres, each point counted once REGARDLESS of its weight:
  // a tail figure should not let far, low-weight points hide large misses. 0 without points.
  double P95Cm() const;
  std::size_t num_points() const { return errors_cm_.count(); }

 private:
  double weighted_sum_cm_ = 0.0;
  double weight_sum_ = 0.0;
  PercentileAccumulator errors_cm_;
};

}  // namespace aura::metrics
