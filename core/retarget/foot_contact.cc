#include "core/retarget/foot_contact.h"

namespace aura {

FootContactDetector::FootContactDetector(const Skeleton& skeleton,
                                         const FootContactThresholds& thresholds)
    : thresholds_(thresholds) {
  for (size_t i = 0; i < kFootJoints.size(); ++i) {
    rest_height_m_[i] = skeleton.rest_positions(kFootJoints[i], 1);
  }
}

const FootContacts& FootContactDetector::Update(const JointTransforms& joints, double dt_s) {
  for (size_t i = 0; i < kFootJoints.size(); ++i) {
    const Eigen::Vector3d& p = joints.world_position[kFootJoints[i]];
    // Without a previous frame the joint counts as still.
    contact_[i] = metrics::IsFootInContact(has_previous_ ? previous_[i] : p, p, rest_height_m_[i],
                                           1.0 / dt_s, thresholds_);
    previous_[i] = p;
  }
  has_previous_ = true;
  return contact_;
}

}  // namespace aura
