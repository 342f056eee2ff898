#include "core/metrics/motion_quality.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

#include "core/skeleton/joints.h"

namespace aura::metrics {

double BoneDirectionErrorDeg(const JointTransforms& target, const JointTransforms& source) {
  constexpr double kMinLength = 1e-9;
  double sum_rad = 0.0;
  int bones = 0;
  for (int j = 1; j < kNumJoints; ++j) {
    const int parent = kJointParents[j];
    const Eigen::Vector3d t = target.world_position[j] - target.world_position[parent];
    const Eigen::Vector3d s = source.world_position[j] - source.world_position[parent];
    if (t.norm() < kMinLength || s.norm() < kMinLength) continue;
    // atan2(|t x s|, t.s) keeps full precision near 0 and 180 degrees, where acos does not.
    sum_rad += std::atan2(t.cross(s).norm(), t.dot(s));
    ++bones;
  }
  return bones > 0 ? sum_rad / bones * 180.0 / std::numbers::pi : 0.0;
}

bool IsFootInContact(const Eigen::Vector3d& previous, const Eigen::Vector3d& current,
                     double rest_height_m, double frame_rate_hz,
                     const FootContactThresholds& thresholds) {
  const double height = current.y() - rest_height_m;
  const double speed = (current - previous).norm() * frame_rate_hz;
  return height <= thresholds.max_height_above_rest_m && speed <= thresholds.max_speed_m_per_s;
}

std::vector<FootContacts> DetectFootContacts(std::span<const JointTransforms> frames,
                                             const Skeleton& skeleton, double frame_rate_hz,
                                             const FootContactThresholds& thresholds) {
  std::vector<FootContacts> contacts(frames.size());
  for (std::size_t t = 0; t < frames.size(); ++t) {
    // Frame 0 borrows frame 1 as its neighbour so a planted first frame is not lost.
    const std::size_t other = t > 0 ? t - 1 : std::min<std::size_t>(1, frames.size() - 1);
    for (std::size_t k = 0; k < kFootJoints.size(); ++k) {
      const int j = kFootJoints[k];
      contacts[t][k] = IsFootInContact(frames[other].world_position[j], frames[t].world_position[j],
                                       skeleton.rest_positions(j, 1), frame_rate_hz, thresholds);
    }
  }
  return contacts;
}

void AddFootSkate(const JointTransforms& target_previous, const JointTransforms& target_current,
                  const FootContacts& source_contacts, SkateSum* sum) {
  for (std::size_t k = 0; k < kFootJoints.size(); ++k) {
    if (!source_contacts[k]) continue;
    const int j = kFootJoints[k];
    const Eigen::Vector3d d = target_current.world_position[j] - target_previous.world_position[j];
    sum->sum_m += std::hypot(d.x(), d.z());
    ++sum->count;
  }
}

double FootSkateCm(std::span<const JointTransforms> target, std::span<const JointTransforms> source,
                   const Skeleton& source_skeleton, double frame_rate_hz,
                   const FootContactThresholds& thresholds) {
  assert(target.size() == source.size() && "FootSkateCm: clips differ in length");
  const std::vector<FootContacts> contacts =
      DetectFootContacts(source, source_skeleton, frame_rate_hz, thresholds);
  SkateSum sum;
  for (std::size_t t = 1; t < target.size(); ++t)
    AddFootSkate(target[t - 1], target[t], contacts[t], &sum);
  return sum.count > 0 ? 100.0 * sum.sum_m / sum.count : 0.0;
}

double MeanJointAcceleration(const JointTransforms& two_back, const JointTransforms& one_back,
                             const JointTransforms& current, double frame_rate_hz) {
  double sum = 0.0;
  for (int j = 0; j < kNumJoints; ++j) {
    sum +=
        (current.world_position[j] - 2.0 * one_back.world_position[j] + two_back.world_position[j])
            .norm();
  }
  return sum / kNumJoints * frame_rate_hz * frame_rate_hz;
}

double MeanJointAcceleration(std::span<const JointTransforms> frames, double frame_rate_hz) {
  if (frames.size() < 3) return 0.0;
  double sum = 0.0;
  for (std::size_t t = 2; t < frames.size(); ++t) {
    sum += MeanJointAcceleration(frames[t - 2], frames[t - 1], frames[t], frame_rate_hz);
  }
  return sum / static_cast<double>(frames.size() - 2);
}

}  // namespace aura::metrics
