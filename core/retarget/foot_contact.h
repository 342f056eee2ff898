// Online foot-ground contact on the source motion (paper eq. 13), one frame at a time, with
// the same per-frame test the quality report uses (metrics::IsFootInContact), so the IK's
// contacts and the report's agree.
#pragma once

#include <array>

#include <Eigen/Core>

#include "core/metrics/motion_quality.h"
#include "core/skeleton/skeleton.h"

namespace aura {

using metrics::FootContacts;
using metrics::FootContactThresholds;
using metrics::kFootJoints;

class FootContactDetector {
 public:
  FootContactDetector(const Skeleton& skeleton, const FootContactThresholds& thresholds = {});

  // Feeds one frame's joint world positions, `dt_s` after the previous one (the first frame
  // judges by height alone). Returns contact per kFootJoints entry.
  const FootContacts& Update(const JointTransforms& joints, double dt_s);
  const FootContacts& contacts() const { return contact_; }
  void Reset() { has_previous_ = false; }

 private:
  FootContactThresholds thresholds_;
  std::array<double, kFootJoints.size()> rest_height_m_{};
  std::array<Eigen::Vector3d, kFootJoints.size()> previous_{};
  FootContacts contact_{};
  bool has_previous_ = false;
};

}  // namespace aura
