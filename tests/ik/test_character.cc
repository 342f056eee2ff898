#include "tests/ik/test_character.h"

#include "core/ik/direction_set.h"
#include "core/ik/so3.h"

namespace aura::ik::testing {
namespace {

// Offsets from the parent for the left side and the midline (metres, scale 1); the right
// side mirrors x.
Eigen::Vector3d LeftOrMidOffset(int j) {
  switch (j) {
    case kLeftHip: return {0.09, -0.08, 0};
    case kSpine1: return {0, 0.10, -0.01};
    case kLeftKnee: return {0.01, -0.38, 0.01};
    case kSpine2: return {0, 0.13, 0};
    case kLeftAnkle: return {0, -0.40, -0.03};
    case kSpine3: return {0, 0.05, 0.01};
    case kLeftFoot: return {0.01, -0.05, 0.12};
    case kNeck: return {0, 0.21, -0.02};
    case kLeftCollar: return {0.07, 0.12, -0.01};
    case kHead: return {0, 0.09, 0.05};
    case kLeftShoulder: return {0.11, 0.03, -0.01};
    case kLeftElbow: return {0.26, -0.01, -0.01};
    case kLeftWrist: return {0.25, 0.01, 0};
    default: break;
  }
  // Fingers: five chains of three from the wrist.
  const int f = (j - kLeftIndex1) / 3, segment = (j - kLeftIndex1) % 3;
  static const Eigen::Vector3d kBase[5] = {
      {0.09, -0.005, 0.025}, {0.095, -0.005, 0.005}, {0.08, -0.01, -0.035},
      {0.09, -0.008, -0.015}, {0.03, -0.015, 0.03}};
  static const Eigen::Vector3d kSegment[5] = {
      {0.035, 0, 0}, {0.038, 0, 0}, {0.025, 0, 0}, {0.033, 0, 0}, {0.028, -0.004, 0.022}};
  return segment == 0 ? kBase[f] : kSegment[f];
}

bool IsRight(int j) {
  return j == kRightHip || j == kRightKnee || j == kRightAnkle || j == kRightFoot ||
         j == kRightCollar || j == kRightShoulder || j == kRightElbow || j == kRightWrist ||
         j >= kRightIndex1;
}

Eigen::Vector3d Offset(int j) {
  if (!IsRight(j)) return LeftOrMidOffset(j);
  Eigen::Vector3d o = LeftOrMidOffset(MirrorJoint(j));
  o.x() = -o.x();
  return o;
}

}  // namespace

TestCharacter MakeTestCharacter(double scale) {
  TestCharacter ch;
  ch.skeleton.rest_positions.row(kPelvis) << 0, 0.95 * scale, 0;
  for (int j = 1; j < kNumJoints; ++j) {
    ch.skeleton.rest_positions.row(j) =
        ch.skeleton.rest_positions.row(kJointParents[j]) + scale * Offset(j).transpose();
  }
  const int num_bones = kNumJoints - 1;
  const int num_skin = 4 * num_bones;
  ch.skin_rest.resize(num_skin, 3);
  ch.skin_weights.Resize(num_skin);
  ch.aura_rest.resize(2 * num_skin, 3);
  ch.aura_weights.Resize(2 * num_skin);
  ch.aura_tets.resize(4 * num_bones, 4);
  for (int j = 1; j < kNumJoints; ++j) {
    const int p = kJointParents[j];
    const Eigen::Vector3d a = ch.skeleton.rest_positions.row(p).transpose();
    const Eigen::Vector3d b = ch.skeleton.rest_positions.row(j).transpose();
    const Eigen::Vector3d axis = (b - a).normalized();
    Eigen::Vector3d u = axis.cross(Eigen::Vector3d::UnitZ());
    if (u.norm() < 0.1) u = axis.cross(Eigen::Vector3d::UnitX());
    u.normalize();
    const Eigen::Vector3d v = axis.cross(u);
    const double radius = 0.02 * scale + 0.1 * (b - a).norm();
    const int v0 = 4 * (j - 1);
    ch.first_vertex_of_bone[j] = v0;
    ch.first_tet_of_bone[j] = 4 * (j - 1);
    for (int k = 0; k < 4; ++k) {
      const double angle = k * M_PI / 2 + 0.3;
      const double t = 0.25 + 0.5 * (k % 2);
      const Eigen::Vector3d radial = std::cos(angle) * u + std::sin(angle) * v;
      const int vi = v0 + k;
      ch.skin_rest.row(vi) = (a + t * (b - a) + radius * radial).transpose();
      ch.aura_rest.row(vi) = ch.skin_rest.row(vi);
      ch.aura_rest.row(num_skin + vi) = (a + t * (b - a) + 2.5 * radius * radial).transpose();
      // Influences: the bone's own joint (the parent p drives segment p -> j), the child j,
      // and the grandparent; 1 to 3 of them, sorted decreasing.
      const int gp = kJointParents[p];
      Eigen::Vector4d w(1, 0, 0, 0);
      Eigen::Vector4i jj(p, 0, 0, 0);
      if (k >= 1) { w << 0.7, 0.3, 0, 0; jj << p, j, 0, 0; }
      if (k >= 2 && gp >= 0) { w << 0.5, 0.3, 0.2, 0; jj << p, j, gp, 0; }
      ch.skin_weights.weights.row(vi) = w.transpose();
      ch.skin_weights.joints.row(vi) = jj.transpose();
      ch.aura_weights.weights.row(vi) = w.transpose();
      ch.aura_weights.joints.row(vi) = jj.transpose();
      // Outer aura vertices: smoother weights (more of the child), as a biharmonic solve does.
      Eigen::Vector4d wo(0.6, 0.4, 0, 0);
      ch.aura_weights.weights.row(num_skin + vi) = wo.transpose();
      ch.aura_weights.joints.row(num_skin + vi) << p, j, 0, 0;
    }
    for (int k = 0; k < 4; ++k) {
      const int s0 = v0 + k, s1 = v0 + (k + 1) % 4, s2 = v0 + (k + 2) % 4;
      ch.aura_tets.row(4 * (j - 1) + k) << s0, s1, num_skin + s0, num_skin + s2;
    }
  }
  return ch;
}

Pose RandomPose(std::mt19937* rng, const Eigen::Vector3d& root, double amplitude) {
  std::uniform_real_distribution<double> u(-1, 1);
  Pose pose;
  pose.root_position = root + 0.1 * amplitude * Eigen::Vector3d(u(*rng), u(*rng), u(*rng));
  for (int j = 0; j < kNumJoints; ++j) {
    Eigen::Vector3d w(u(*rng), u(*rng), u(*rng));
    w *= amplitude / std::sqrt(3.0);
    pose.local_rotations[j] = ExpQuaternion(w);
  }
  return pose;
}

std::vector<InteractionConstraint> RandomConstraints(const TestCharacter& a,
                                                     const TestCharacter& b, int count,
                                                     std::mt19937* rng) {
  std::uniform_real_distribution<double> u(0.05, 1);
  std::vector<InteractionConstraint> out(count);
  for (int i = 0; i < count; ++i) {
    InteractionConstraint& c = out[i];
    c.character = i % 2;
    const TestCharacter& self = c.character == 0 ? a : b;
    const TestCharacter& partner = c.character == 0 ? b : a;
    c.skin_vertex = static_cast<int>((*rng)() % self.skin_rest.rows());
    c.partner_tet = static_cast<int>((*rng)() % partner.aura_tets.rows());
    c.barycentric = Eigen::Vector4d(u(*rng), u(*rng), u(*rng), u(*rng));
    c.barycentric /= c.barycentric.sum();
    c.weight = u(*rng) / count;
  }
  return out;
}

CharacterTargets TargetsFromPose(const Skeleton& skeleton, const Pose& pose,
                                 const DirectionOptions& options) {
  CharacterTargets t;
  t.root_position = pose.root_position;
  t.directions = DirectionTargetsFromPose(skeleton, pose, options);
  t.joint_angles = pose;
  JointTransforms joints;
  ForwardKinematics(skeleton, pose, &joints);
  for (int j : {kLeftAnkle, kRightAnkle, kLeftFoot, kRightFoot}) {
    t.positions[t.num_positions++] = PositionTarget{j, joints.world_position[j], 1.0};
  }
  return t;
}

}  // namespace aura::ik::testing
