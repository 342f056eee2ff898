#include "core/body/proportions.h"

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

namespace aura {
namespace {

using Vec3 = Eigen::Vector3d;

constexpr double kDeg = std::numbers::pi / 180;

// Per finger (index, middle, pinky, ring order of joints.h; thumb separate), in units of the
// hand length: knuckle position along u and s, spread angle (toward the thumb), three
// segment lengths (proximal, middle, distal to the tip centre).
struct FingerSpec {
  double u, s, spread_deg, l1, l2, l3;
};
constexpr FingerSpec kFingers[4] = {
    {0.44, 0.125, 9, 0.215, 0.130, 0.095},    // index
    {0.46, 0.010, 1, 0.240, 0.150, 0.105},    // middle
    {0.38, -0.215, -17, 0.170, 0.100, 0.085}, // pinky
    {0.43, -0.105, -8, 0.225, 0.140, 0.100},  // ring
};
constexpr double kTipFraction[4] = {0.095 / 0.130, 0.105 / 0.150, 0.085 / 0.100, 0.100 / 0.140};
constexpr double kThumbTipFraction = 0.13 / 0.16;

void SetJoint(Skeleton* s, int joint, const Vec3& p) { s->rest_positions.row(joint) = p.transpose(); }

}  // namespace

Skeleton SkeletonForShape(const BodyShape& shape) {
  const double H = shape.height_m, f = shape.female;
  const double sw = shape.shoulder_width * (1 - 0.08 * f);
  const double hw = shape.hip_width * (1 + 0.08 * f);
  const double leg = shape.leg_length, arm = shape.arm_length;
  // Trunk heights between the hip joint and the neck are remapped so a longer leg shortens
  // the trunk, keeping the neck, head and crown where the stature puts them.
  const double hip_y = 0.515 * H * leg, neck_y = 0.835 * H;
  auto trunk = [&](double frac) { return hip_y + (frac - 0.515) / (0.835 - 0.515) * (neck_y - hip_y); };

  Skeleton s;
  SetJoint(&s, kPelvis, {0, trunk(0.545), -0.005 * H});
  SetJoint(&s, kSpine1, {0, trunk(0.600), -0.012 * H});
  SetJoint(&s, kSpine2, {0, trunk(0.665), -0.008 * H});
  SetJoint(&s, kSpine3, {0, trunk(0.715), -0.004 * H});
  SetJoint(&s, kNeck, {0, neck_y, -0.012 * H});
  SetJoint(&s, kHead, {0, kHeadJointStatureFraction * H, 0.004 * H});

  // Left side; the right side is its mirror image (x -> -x).
  const double hip_x = 0.050 * H * hw;
  SetJoint(&s, kLeftHip, {hip_x, hip_y, 0});
  SetJoint(&s, kLeftKnee, {hip_x + 0.012 * H * leg, 0.285 * H * leg, 0.004 * H});
  SetJoint(&s, kLeftAnkle, {hip_x + 0.022 * H * leg, 0.045 * H * leg, -0.008 * H});
  SetJoint(&s, kLeftFoot, {hip_x + 0.026 * H * leg, 0.014 * H, 0.072 * H});

  SetJoint(&s, kLeftCollar, {0.040 * H * sw, trunk(0.800), -0.006 * H});
  const Vec3 shoulder(0.100 * H * sw, trunk(0.800), -0.010 * H);
  const Vec3 down_arm(std::cos(40 * kDeg), -std::sin(40 * kDeg), 0);
  const Vec3 elbow = shoulder + 0.186 * H * arm * down_arm;
  const Vec3 wrist = elbow + 0.146 * H * arm * down_arm;
  SetJoint(&s, kLeftShoulder, shoulder);
  SetJoint(&s, kLeftElbow, elbow);
  SetJoint(&s, kLeftWrist, wrist);

  // Hand frame: u along the fingers, palm normal n down/backward, s = n x u toward the thumb.
  const double hl = 0.108 * H * arm;
  const Vec3 u = down_arm;
  const Vec3 n_down(-std::sin(40 * kDeg), -std::cos(40 * kDeg), 0);
  const Vec3 n = (std::cos(25 * kDeg) * n_down + std::sin(25 * kDeg) * Vec3(0, 0, -1)).normalized();
  const Vec3 side = n.cross(u);
  const int first[4] = {kLeftIndex1, kLeftMiddle1, kLeftPinky1, kLeftRing1};
  for (int i = 0; i < 4; ++i) {
    const FingerSpec& fs = kFingers[i];
    const double a = fs.spread_deg * kDeg;
    const Vec3 dir = std::cos(a) * u + std::sin(a) * side;
    const Vec3 j1 = wrist + hl * (fs.u * u + fs.s * side);
    const Vec3 j2 = j1 + hl * fs.l1 * dir;
    SetJoint(&s, first[i], j1);
    SetJoint(&s, first[i] + 1, j2);
    SetJoint(&s, first[i] + 2, j2 + hl * fs.l2 * dir);
  }
  // Thumb: carpometacarpal joint at the heel of the palm on the thumb side, opening away.
  const Vec3 t1 = wrist + hl * (0.10 * u + 0.13 * side + 0.04 * n);
  const Vec3 d1 = (0.55 * u + 0.75 * side + 0.35 * n).normalized();
  const Vec3 t2 = t1 + hl * 0.20 * d1;
  const Vec3 d2 = (0.78 * u + 0.58 * side + 0.22 * n).normalized();
  SetJoint(&s, kLeftThumb1, t1);
  SetJoint(&s, kLeftThumb2, t2);
  SetJoint(&s, kLeftThumb3, t2 + hl * 0.16 * d2);

  for (int j = 0; j < kNumJoints; ++j) {
    const int m = MirrorJoint(j);
    if (m == j || s.rest_positions(j, 0) <= 0) continue;  // midline, or already the right side
    s.rest_positions.row(m) = s.rest_positions.row(j);
    s.rest_positions(m, 0) = -s.rest_positions(j, 0);
  }
  return s;
}

HandFrame HandFrameOf(const Skeleton& skeleton, bool left) {
  auto P = [&](int j) -> Vec3 { return skeleton.rest_positions.row(j).transpose(); };
  const int off = left ? 0 : kRightIndex1 - kLeftIndex1;
  const int wrist = left ? kLeftWrist : kRightWrist;
  HandFrame h;
  const Vec3 to_middle = P(kLeftMiddle1 + off) - P(wrist);
  h.u = to_middle.normalized();
  const Vec3 across = P(kLeftIndex1 + off) - P(kLeftPinky1 + off);
  h.s = (across - across.dot(h.u) * h.u).normalized();
  h.n = left ? h.u.cross(h.s) : h.s.cross(h.u);
  h.length = to_middle.norm() / kFingers[1].u;
  return h;
}

Eigen::Vector3d FingertipCentre(const Skeleton& skeleton, int joint3) {
  const Vec3 j3 = skeleton.rest_positions.row(joint3).transpose();
  const Vec3 j2 = skeleton.rest_positions.row(joint3 - 1).transpose();
  const int finger = (joint3 - kLeftIndex3) % 15 / 3;  // 0 index .. 3 ring, 4 thumb
  const double frac = finger == 4 ? kThumbTipFraction : kTipFraction[finger];
  return j3 + frac * (j3 - j2);
}

}  // namespace aura
