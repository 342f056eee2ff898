// Motion-quality figures of a retargeted pair against its source (the report's
// bone_direction_error_deg, foot_skate_cm and jitter; retarget_report.h): bone-direction error,
// foot skate during source foot contact, and jitter. Each has a per-frame kernel (what a streaming
// accumulator calls) and a whole-clip form over a trajectory. Joint frames come from
// ForwardKinematics: world frame, metres, +Y up; the ground is the plane y = 0.
#pragma once

#include <Eigen/Core>
#include <array>
#include <span>
#include <vector>

#include "core/skeleton/skeleton.h"

namespace aura::metrics {

// ---- Bone directions -----------------------------------------------------------------------

// Mean over bones (every non-root joint j: the unit vector from parent(j) to j) of the angle,
// degrees, between the target's and the source's world bone directions, for one frame. Bones
// shorter than 1e-9 m in either character are skipped (they have no direction). Both
// characters use the canonical 52-joint skeleton.
double BoneDirectionErrorDeg(const JointTransforms& target, const JointTransforms& source);

// ---- Foot contact (paper eq. 13's indicator I(i)) ---------------------------------------------

// The joints whose ground contact is detected and whose skate is measured: both ankles and
// both toe-base ("foot") joints, each on its own, so a heel lifting while the toes stay
// planted is still a contact of the toe joint.
inline constexpr std::array<int, 4> kFootJoints = {kLeftAnkle, kRightAnkle, kLeftFoot, kRightFoot};
using FootContacts = std::array<bool, kFootJoints.size()>;

// A foot joint is in contact when it is near its rest height AND nearly still: the paper's
// "distance to the ground and speed less than thresholds". Rest height rather than y = 0
// because the joint sits above the sole (an ankle is ~8 cm up when standing).
struct FootContactThresholds {
  double max_height_above_rest_m = 0.05;  // y - rest y <= 5 cm
  double max_speed_m_per_s = 0.2;         // |p_t - p_{t-1}| * fps <= 0.2 m/s
};

// Per-frame kernel: contact of one joint at frame t from its world positions at t - 1 and t
// (a backward difference, so the detector is causal and a stream can run it frame by frame).
bool IsFootInContact(const Eigen::Vector3d& previous, const Eigen::Vector3d& current,
                     double rest_height_m, double frame_rate_hz,
                     const FootContactThresholds& thresholds = {});

// Contacts of kFootJoints for every frame of a clip; rest heights from skeleton.rest_positions.
// Frame 0 has no previous frame and uses frame 1 as its neighbour (a one-frame clip: speed 0).
std::vector<FootContacts> DetectFootContacts(std::span<const JointTransforms> frames,
                                             const Skeleton& skeleton, double frame_rate_hz,
                                             const FootContactThresholds& thresholds = {});

// ---- Foot skate --------------------------------------------------------------------------------

// Sum and count of the target's horizontal (x, z) foot-joint displacement from frame t - 1 to
// t, metres, over the kFootJoints whose SOURCE joint is in contact at t. Skate is the mean,
// sum / count: how far a planted foot slides per frame.
struct SkateSum {
  double sum_m = 0.0;
  int count = 0;
};
void AddFootSkate(const JointTransforms& target_previous, const JointTransforms& target_current,
                  const FootContacts& source_contacts, SkateSum* sum);

// Whole clip: mean skate, centimetres per contact frame (0 if the source never touches the
// ground). target and source have the same frame count; the source skeleton sets the rest
// heights of the contact detector.
double FootSkateCm(std::span<const JointTransforms> target, std::span<const JointTransforms> source,
                   const Skeleton& source_skeleton, double frame_rate_hz,
                   const FootContactThresholds& thresholds = {});

// ---- Jitter ------------------------------------------------------------------------------------

// Mean over all 52 joints of |p_t - 2 p_{t-1} + p_{t-2}| * fps^2, m/s^2: the second difference
// (the acceleration at t - 1), exact for quadratics, so constant velocity gives 0.
double MeanJointAcceleration(const JointTransforms& two_back, const JointTransforms& one_back,
                             const JointTransforms& current, double frame_rate_hz);

// Whole clip: mean of the above over frames 2..n-1 (0 for fewer than 3 frames), m/s^2.
double MeanJointAcceleration(std::span<const JointTransforms> frames, double frame_rate_hz);

}  // namespace aura::metrics
