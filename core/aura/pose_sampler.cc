#include "core/aura/pose_sampler.h"

#include <cmath>
#include <random>

#include "core/skeleton/joints.h"

namespace aura {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

JointLimit Cone(double swing, double twist) {
  JointLimit l;
  l.kind = JointLimit::Kind::kCone;
  l.max_swing_deg = swing;
  l.max_twist_deg = twist;
  return l;
}

JointLimit Hinge(const Eigen::Vector3d& toward, double lo, double hi) {
  JointLimit l;
  l.kind = JointLimit::Kind::kHinge;
  l.flex_toward = toward;
  l.min_deg = lo;
  l.max_deg = hi;
  return l;
}

int MainChild(int joint) {
  if (joint == kPelvis) return kSpine1;
  if (joint == kSpine3) return kNeck;
  if (joint == kLeftWrist) return kLeftMiddle1;
  if (joint == kRightWrist) return kRightMiddle1;
  for (int c = joint + 1; c < kNumJoints; ++c)
    if (kJointParents[c] == joint) return c;
  return -1;
}

Eigen::Vector3d AnyPerpendicular(const Eigen::Vector3d& d) {
  const Eigen::Vector3d a = std::abs(d.x()) < 0.9 ? Eigen::Vector3d::UnitX()
                                                   : Eigen::Vector3d::UnitY();
  return d.cross(a).normalized();
}

}  // namespace

JointLimit PlausibleLimit(int joint) {
  switch (joint) {
    case kPelvis: return {};
    case kLeftHip: case kRightHip: return Cone(70, 30);
    case kLeftKnee: case kRightKnee: return Hinge(-Eigen::Vector3d::UnitZ(), 0, 140);
    case kLeftAnkle: case kRightAnkle: return Cone(30, 15);
    case kLeftFoot: case kRightFoot: return Cone(20, 0);
    case kSpine1: case kSpine2: case kSpine3: return Cone(15, 15);
    case kNeck: return Cone(25, 30);
    case kHead: return Cone(20, 30);
    case kLeftCollar: case kRightCollar: return Cone(10, 5);
    case kLeftShoulder: case kRightShoulder: return Cone(90, 60);
    case kLeftElbow: case kRightElbow: return Hinge(Eigen::Vector3d::UnitZ(), 0, 145);
    case kLeftWrist: case kRightWrist: return Cone(60, 50);
    default: break;
  }
  // Fingers: joints 22..51, three segments per finger, thumb last of each hand.
  const int in_hand = (joint - kLeftIndex1) % 15;
  if (in_hand >= 12) return Cone(35, 20);  // thumb
  return Hinge(-Eigen::Vector3d::UnitY(), 0, in_hand % 3 == 0 ? 90 : 100);
}

Eigen::Vector3d BoneDirection(const Skeleton& skeleton, int joint) {
  const int child = MainChild(joint);
  Eigen::Vector3d d = child >= 0 ? skeleton.RestOffset(child) : skeleton.RestOffset(joint);
  if (d.norm() < 1e-9) d = Eigen::Vector3d::UnitY();
  return d.normalized();
}

std::vector<Pose> SamplePlausiblePoses(const Skeleton& skeleton, int count, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Pose> poses(count, Pose::Rest(skeleton));
  for (Pose& pose : poses) {
    for (int j = 0; j < kNumJoints; ++j) {
      const JointLimit l = PlausibleLimit(j);
      const Eigen::Vector3d d = BoneDirection(skeleton, j);
      Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
      if (l.kind == JointLimit::Kind::kCone) {
        // Swing axis uniform around the bone, then a twist about the bone.
        const Eigen::Vector3d p = AnyPerpendicular(d);
        const Eigen::Vector3d axis = Eigen::AngleAxisd(2 * M_PI * unit(rng), d) * p;
        const double swing = l.max_swing_deg * unit(rng) * kDegToRad;
        const double twist = l.max_twist_deg * (2 * unit(rng) - 1) * kDegToRad;
        q = Eigen::AngleAxisd(swing, axis) * Eigen::AngleAxisd(twist, d);
      } else if (l.kind == JointLimit::Kind::kHinge) {
        Eigen::Vector3d axis = d.cross(l.flex_toward);
        if (axis.norm() < 1e-6) axis = AnyPerpendicular(d);
        const double angle = (l.min_deg + (l.max_deg - l.min_deg) * unit(rng)) * kDegToRad;
        q = Eigen::AngleAxisd(angle, axis.normalized());
      }
      pose.local_rotations[j] = q;
    }
  }
  return poses;
}

}  // namespace aura
