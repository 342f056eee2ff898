#include "core/body/implicit_body.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "core/body/proportions.h"
#include "core/body/sdf_primitives.h"

namespace aura {
namespace {

using Vec3 = Eigen::Vector3d;
using Prim = ImplicitBody::Primitive;

// Beyond this distance from a part's bounding sphere the part is not evaluated. Larger than
// every blend radius plus the 3 cm band in which Value() is exact.
constexpr double kCullBand = 0.08;

Prim Cone(int joint, const Vec3& a, const Vec3& b, double ra, double rb, double blend, double edge) {
  Prim p{.kind = Prim::kRoundCone, .joint = joint, .a = a, .b = b, .ra = ra, .rb = rb};
  p.blend = blend;
  p.edge = edge;
  return p;
}
Prim Ellipsoid(int joint, const Vec3& c, const Vec3& r, double blend, double edge,
               const Eigen::Matrix3d& axes = Eigen::Matrix3d::Identity()) {
  Prim p{.kind = Prim::kEllipsoid, .joint = joint, .a = c, .b = c};
  p.axes = axes;
  p.r = r;
  p.blend = blend;
  p.edge = edge;
  return p;
}
Prim Box(int joint, const Vec3& c, const Eigen::Matrix3d& axes, const Vec3& half, double round,
         double blend, double edge) {
  Prim p{.kind = Prim::kRoundBox, .joint = joint, .a = c, .b = c, .ra = round};
  p.axes = axes;
  p.r = half;
  p.blend = blend;
  p.edge = edge;
  return p;
}

}  // namespace

double Prim::Value(const Vec3& p) const {
  switch (kind) {
    case kRoundCone: return sdf::RoundCone(p, a, b, ra, rb);
    case kEllipsoid: return sdf::Ellipsoid(p, a, axes, r);
    case kRoundBox: return sdf::RoundBox(p, a, axes, r, ra);
  }
  return 0;
}

double Prim::BoundRadius() const {
  if (kind == kRoundCone) return 0.5 * (b - a).norm() + std::max(ra, rb);
  return kind == kEllipsoid ? r.maxCoeff() : r.norm();
}

void ImplicitBody::Part::Seal() {
  for (Prim& q : prims) {
    q.centre = 0.5 * (q.a + q.b);
    q.bound = q.BoundRadius();
    // Cones and boxes are exact distances, so the sphere bounds them. The ellipsoid's value
    // k0 (k0 - 1) / k1 is only a bound on distance; since k1 <= k0 / r_min and
    // k0 >= |q| / r_max, it is >= (|q| - r_max) r_min / r_max outside the sphere.
    q.bound_scale = q.kind == Prim::kEllipsoid ? q.r.minCoeff() / q.r.maxCoeff() : 1.0;
  }
  centre.setZero();
  for (const Prim& q : prims) centre += 0.5 * (q.a + q.b);
  centre /= static_cast<double>(prims.size());
  radius = 0;
  for (const Prim& q : prims)
    radius = std::max(radius, (0.5 * (q.a + q.b) - centre).norm() + q.BoundRadius());
}

double ImplicitBody::Part::Value(const Vec3& p) const {
  const double lower = (p - centre).norm() - radius;
  if (lower > kCullBand) return lower;
  double v = prims[0].Value(p);
  for (size_t i = 1; i < prims.size(); ++i) {
    // SmoothMin(v, x, k) is exactly v once x >= v + k: skipping is bit-identical.
    if (prims[i].LowerBound(p) >= v + prims[i].blend) continue;
    v = sdf::SmoothMin(v, prims[i].Value(p), prims[i].blend);
  }
  return v;
}

double ImplicitBody::Hand::Value(const Vec3& p) const {
  const double lower = (p - bound.centre).norm() - bound.radius;
  if (lower > kCullBand) return lower;
  const double palm_value = palm.Value(p);
  double v = palm_value;
  for (int i = 0; i < 5; ++i) v = std::min(v, sdf::SmoothMin(palm_value, fingers[i].Value(p), web[i]));
  return v;
}

namespace {

// Relative edge lengths (ImplicitBody::RelativeEdgeLength) of the regions.
constexpr double kTrunkEdge = 1.0, kLimbEdge = 0.8, kFaceEdge = 0.5, kFootEdge = 0.45;

// What every step of the construction sizes its primitives by: the rest joints, the shape's
// breadths and female blend f, the girths (torso, limbs, extremities) and the stature unit U.
struct BodySizing {
  const Skeleton& sk;
  double f, tg, lg, eg, sw, hw, U, sole_y;

  Vec3 P(int j) const { return sk.rest_positions.row(j).transpose(); }
  double mix(double male, double female) const { return male + f * (female - male); }

  void AddTrunk(std::vector<Prim>* core) const;
  void AddNeckAndHead(std::vector<Prim>* core) const;
  ImplicitBody::Part MakeLeg(int side) const;
  ImplicitBody::Part MakeArm(int side) const;
  ImplicitBody::Hand MakeHand(int side) const;
};

// Trunk, from the pelvis up: pelvis, spine, abdomen, chest, and per side the gluteal mass,
// the pectoral / breast and the shoulder girdle.
void BodySizing::AddTrunk(std::vector<Prim>* core) const {
  std::vector<Prim>& c = *core;
  const double kt = 0.035 * U;
  c.push_back(Ellipsoid(kPelvis, P(kPelvis) + Vec3(0, -0.012 * U, -0.002 * U),
                        U * Vec3(mix(0.085, 0.094) * hw * tg, 0.060, mix(0.060, 0.066) * tg), 0,
                        kTrunkEdge));
  c.push_back(Ellipsoid(kSpine1, P(kSpine1) + Vec3(0, 0.01 * U, 0.004 * U),
                        U * Vec3(mix(0.081, 0.068) * tg, 0.052, mix(0.056, 0.052) * tg), kt,
                        kTrunkEdge));
  c.push_back(Ellipsoid(kSpine2, P(kSpine2) + Vec3(0, 0, 0.008 * U),
                        U * Vec3(mix(0.084, 0.072) * tg, 0.056, mix(0.058, 0.052) * tg), kt,
                        kTrunkEdge));
  // Abdomen in front of the lower spine: nearly flush on an average body, it carries the
  // extra girth of a heavy one forward and low, where the belly is.
  const double belly = std::max(0.0, tg - 1);
  c.push_back(Ellipsoid(kSpine1, P(kSpine1) + Vec3(0, -0.012 * U, (0.016 + 0.07 * belly) * U),
                        U * Vec3(0.066 * tg, 0.058 + 0.03 * belly, 0.044 * tg), 1.2 * kt,
                        kTrunkEdge));
  c.push_back(Ellipsoid(
      kSpine3, P(kSpine3) + Vec3(0, 0.022 * U, 0.002 * U),
      U * Vec3(mix(0.090, 0.080) * sw * std::sqrt(tg), 0.074, mix(0.064, 0.058) * std::sqrt(tg)),
      kt, kTrunkEdge));
  for (int side = 0; side < 2; ++side) {
    const double sx = side == 0 ? 1 : -1;
    // Gluteal mass behind the hip joints; pectoral / breast in front of the chest.
    const Vec3 hip = P(side == 0 ? kLeftHip : kRightHip);
    c.push_back(Ellipsoid(kPelvis,
                          Vec3(0.62 * hip.x(), P(kPelvis).y() - 0.034 * U,
                               P(kPelvis).z() - mix(0.026, 0.032) * U * tg),
                          U * Vec3(0.048 * tg, 0.054, mix(0.038, 0.046) * tg), kt, kTrunkEdge));
    const double chest_front = P(kSpine3).z() + 0.002 * U + mix(0.064, 0.058) * U * std::sqrt(tg);
    const Vec3 breast_r = U * Vec3(mix(0.046, 0.037), mix(0.036, 0.036), mix(0.013, 0.034)) * std::sqrt(tg);
    c.push_back(
        Ellipsoid(kSpine3,
                  Vec3(sx * mix(0.048, 0.048) * U * sw, P(kSpine3).y() + mix(0.030, 0.012) * U,
                       chest_front - mix(0.010, 0.018) * U),
                  breast_r, mix(0.03, 0.02) * U, kTrunkEdge * 0.8));
    // Shoulder girdle: collar to shoulder (trapezius and deltoid).
    const int collar = side == 0 ? kLeftCollar : kRightCollar;
    const int shoulder = side == 0 ? kLeftShoulder : kRightShoulder;
    const Vec3 collar_root(sx * 0.012 * U, P(collar).y() - 0.006 * U, P(collar).z());
    c.push_back(Cone(collar, collar_root, P(shoulder), 0.034 * U * std::sqrt(tg),
                     mix(0.033, 0.029) * U * lg, kt, kTrunkEdge));
  }
}

// Neck, skull, jaw, nose and ears.
void BodySizing::AddNeckAndHead(std::vector<Prim>* core) const {
  std::vector<Prim>& c = *core;
  const Vec3 neck_base = P(kNeck) - Vec3(0, 0.03 * U, 0);
  c.push_back(Cone(kNeck, neck_base, P(kHead), mix(0.033, 0.030) * U * tg,
                   mix(0.030, 0.026) * U * eg, 0.025 * U, kLimbEdge));
  const Vec3 head = P(kHead);
  const double head_r = mix(1.0, 0.96) * U;
  c.push_back(Ellipsoid(kHead, head + Vec3(0, 0.040 * U, 0.010 * U),
                        Vec3(0.043 * head_r, 0.065 * U, 0.053 * head_r), 0.02 * U, kFaceEdge));
  c.push_back(Ellipsoid(kHead, head + Vec3(0, 0.004 * U, 0.024 * U),
                        Vec3(0.034 * head_r, 0.032 * U, 0.038 * head_r), 0.025 * U, kFaceEdge));
  c.push_back(Cone(kHead, head + Vec3(0, 0.040 * U, 0.058 * head_r),
                   head + Vec3(0, 0.019 * U, 0.064 * head_r), 0.004 * U, 0.0075 * U, 0.008 * U,
                   kFaceEdge * 0.8));
  for (double sx : {1.0, -1.0}) {
    c.push_back(Ellipsoid(kHead, head + Vec3(sx * 0.041 * head_r, 0.028 * U, -0.006 * U),
                          U * Vec3(0.007, 0.017, 0.010), 0.005 * U, kFaceEdge * 0.8));
  }
}

// Leg: thigh, shin (+ calf), heel, foot, toes. side: 0 left, 1 right.
ImplicitBody::Part BodySizing::MakeLeg(int side) const {
  const int o = side;  // left/right joint enums alternate for limbs
  ImplicitBody::Part leg;
  const Vec3 hip = P(kLeftHip + o), knee = P(kLeftKnee + o), ankle = P(kLeftAnkle + o),
             ball = P(kLeftFoot + o);
  leg.prims.push_back(Cone(kLeftHip + o, hip + Vec3(0, 0.02 * U, 0), knee,
                           mix(0.052, 0.056) * U * lg, 0.031 * U * lg, 0, kLimbEdge));
  leg.prims.push_back(
      Cone(kLeftKnee + o, knee, ankle, 0.031 * U * lg, 0.0175 * U * eg, 0.02 * U, kLimbEdge));
  leg.prims.push_back(Ellipsoid(kLeftKnee + o, knee + 0.3 * (ankle - knee) + Vec3(0, 0, -0.011 * U),
                                U * Vec3(0.027 * lg, 0.07, 0.027 * lg), 0.02 * U, kLimbEdge));
  Eigen::Matrix3d foot_axes;
  Vec3 fwd = ball - ankle;
  fwd.y() = 0;
  fwd.normalize();
  const Vec3 up(0, 1, 0);
  foot_axes.row(0) = up.cross(fwd).transpose();
  foot_axes.row(1) = up.transpose();
  foot_axes.row(2) = fwd.transpose();
  const Vec3 heel = ankle + Vec3(0, 0, 0) - 0.028 * U * fwd;
  const Vec3 heel_low(heel.x(), sole_y + 0.026 * U, heel.z());
  leg.prims.push_back(
      Cone(kLeftAnkle + o, ankle, heel_low, 0.019 * U * eg, 0.024 * U * eg, 0.012 * U, kFootEdge));
  const Vec3 mid_foot = 0.5 * (heel_low + ball);
  const double foot_len = (ball - heel_low).dot(fwd);
  leg.prims.push_back(Ellipsoid(kLeftAnkle + o, Vec3(mid_foot.x(), sole_y, mid_foot.z()),
                                U * Vec3(0.030 * eg, 0.038 * eg, 0.5 * foot_len / U + 0.018),
                                0.022 * U, kFootEdge, foot_axes));
  const double toe_half_h = 0.012 * U * eg;
  leg.prims.push_back(
      Box(kLeftFoot + o, Vec3(ball.x(), sole_y + toe_half_h, ball.z()) + 0.018 * U * fwd, foot_axes,
          Vec3(0.026 * U * eg, toe_half_h, 0.030 * U), 0.0105 * U, 0.02 * U, kFootEdge));
  leg.Seal();
  return leg;
}

// Arm: upper arm and forearm. side: 0 left, 1 right.
ImplicitBody::Part BodySizing::MakeArm(int side) const {
  const int o = side;
  ImplicitBody::Part arm;
  const Vec3 shoulder = P(kLeftShoulder + o), elbow = P(kLeftElbow + o), wrist = P(kLeftWrist + o);
  arm.prims.push_back(Cone(kLeftShoulder + o, shoulder, elbow, mix(0.029, 0.026) * U * lg,
                           mix(0.020, 0.018) * U * lg, 0, kLimbEdge));
  arm.prims.push_back(Cone(kLeftElbow + o, elbow, wrist, mix(0.0225, 0.020) * U * lg,
                           mix(0.0145, 0.013) * U * eg, 0.015 * U, kLimbEdge));
  arm.Seal();
  return arm;
}

// Hand: palm box plus five finger chains, each blended only with the palm. side: 0 left,
// 1 right.
ImplicitBody::Hand BodySizing::MakeHand(int side) const {
  const bool left = side == 0;
  const int o = side;
  ImplicitBody::Hand hand;
  const Vec3 wrist = P(kLeftWrist + o);
  const HandFrame hf = HandFrameOf(sk, left);
  const double hl = hf.length;
  Eigen::Matrix3d hand_axes;
  hand_axes.row(0) = hf.u.transpose();
  hand_axes.row(1) = hf.s.transpose();
  hand_axes.row(2) = hf.n.transpose();
  const int hj = left ? 0 : kRightIndex1 - kLeftIndex1;
  const double e_palm = 0.35, e_finger = 0.25;
  const Vec3 palm_c = wrist + hl * (0.235 * hf.u - 0.035 * hf.s);
  hand.palm.prims.push_back(Box(kLeftWrist + o, palm_c, hand_axes,
                                hl * Vec3(0.235, 0.205, mix(0.072, 0.066) * eg), 0.05 * hl, 0,
                                e_palm));
  hand.palm.Seal();
  const double finger_scale[5] = {1.0, 1.03, 0.86, 0.96, 1.22};
  for (int i = 0; i < 5; ++i) {
    const int j1 = kLeftIndex1 + hj + 3 * i;
    const double rs = finger_scale[i] * mix(1.0, 0.92) * hl * eg;
    const Vec3 tip = FingertipCentre(sk, j1 + 2);
    ImplicitBody::Part& fp = hand.fingers[i];
    const double r1 = 0.044 * rs, r2 = 0.040 * rs, r3 = 0.036 * rs, r4 = 0.032 * rs;
    const Vec3 start = i == 4 ? P(j1) : P(j1) - 0.04 * hl * hf.u;
    fp.prims.push_back(Cone(j1, start, P(j1 + 1), i == 4 ? 0.07 * rs : r1, r2, 0, e_finger));
    fp.prims.push_back(Cone(j1 + 1, P(j1 + 1), P(j1 + 2), r2, r3, 0, e_finger));
    fp.prims.push_back(Cone(j1 + 2, P(j1 + 2), tip, r3, r4, 0, e_finger));
    fp.Seal();
    hand.web[i] = (i == 4 ? 0.06 : 0.035) * hl;
  }
  hand.bound.prims = hand.palm.prims;
  for (const ImplicitBody::Part& fp : hand.fingers)
    hand.bound.prims.insert(hand.bound.prims.end(), fp.prims.begin(), fp.prims.end());
  hand.bound.Seal();
  return hand;
}

}  // namespace

ImplicitBody::ImplicitBody(const Skeleton& sk, const BodyShape& shape, const BodyGirth& g, double U,
                           double sole_y)
    : sole_y_(sole_y), hip_blend_(0.03 * U), shoulder_blend_(0.03 * U), wrist_blend_(0.012 * U) {
  const BodySizing sizing{.sk = sk,
                          .f = shape.female,
                          .tg = g.torso,
                          .lg = g.limbs,
                          .eg = g.extremities,
                          .sw = shape.shoulder_width,
                          .hw = shape.hip_width,
                          .U = U,
                          .sole_y = sole_y};
  sizing.AddTrunk(&core_.prims);
  sizing.AddNeckAndHead(&core_.prims);
  core_.Seal();
  for (int side = 0; side < 2; ++side) {
    legs_[side] = sizing.MakeLeg(side);
    arms_[side] = sizing.MakeArm(side);
    hands_[side] = sizing.MakeHand(side);
  }
  IndexPrimitives();
}

void ImplicitBody::IndexPrimitives() {
  box_min_ = Vec3::Constant(std::numeric_limits<double>::infinity());
  box_max_ = -box_min_;
  auto add = [&](const Part& part) {
    for (const Prim& q : part.prims) {
      all_.push_back(&q);
      const double r = q.BoundRadius();
      for (const Vec3& e : {q.a, q.b}) {
        const double rr = q.kind == Prim::kRoundCone ? std::max(q.ra, q.rb) : r;
        box_min_ = box_min_.cwiseMin(e - Vec3::Constant(rr));
        box_max_ = box_max_.cwiseMax(e + Vec3::Constant(rr));
      }
    }
  };
  add(core_);
  for (int s = 0; s < 2; ++s) {
    add(legs_[s]);
    add(arms_[s]);
    add(hands_[s].palm);
    for (const Part& fp : hands_[s].fingers) add(fp);
  }
  box_min_ -= Vec3::Constant(0.02);
  box_max_ += Vec3::Constant(0.02);
}

double ImplicitBody::Value(const Vec3& p) const {
  double v = core_.Value(p);
  for (int s = 0; s < 2; ++s) {
    // The foot blends must not bulge through the floor: cut at the sole with a 4 mm round.
    const double leg = -sdf::SmoothMin(-legs_[s].Value(p), p.y() - sole_y_, 0.004);
    v = sdf::SmoothMin(v, leg, hip_blend_);
  }
  for (int s = 0; s < 2; ++s) {
    const double arm = sdf::SmoothMin(arms_[s].Value(p), hands_[s].Value(p), wrist_blend_);
    v = sdf::SmoothMin(v, arm, shoulder_blend_);
  }
  return v;
}

Eigen::Vector3d ImplicitBody::Gradient(const Vec3& p) const {
  constexpr double h = 1e-4;
  Vec3 g;
  for (int i = 0; i < 3; ++i) {
    Vec3 d = Vec3::Zero();
    d[i] = h;
    g[i] = (Value(p + d) - Value(p - d)) / (2 * h);
  }
  return g;
}

Eigen::Vector3d ImplicitBody::Project(const Vec3& p) const {
  Vec3 x = p;
  for (int it = 0; it < 8; ++it) {
    const double v = Value(x);
    if (std::abs(v) < 1e-7) break;
    const Vec3 g = Gradient(x);
    const double g2 = std::max(g.squaredNorm(), 1e-6);
    Vec3 step = v * g / g2;
    const double len = step.norm();
    if (len > 0.01) step *= 0.01 / len;  // stay on the nearby sheet
    x -= step;
  }
  return x;
}

double ImplicitBody::RelativeEdgeLength(const Vec3& p) const {
  // Primitives whose lower bound is 0.1 m beyond one evaluated value weigh < e^-10 of the
  // nearest: they are skipped (left at +inf). The rest are evaluated exactly.
  thread_local std::vector<double> d;
  d.resize(all_.size());
  size_t nearest = 0;
  for (size_t i = 0; i < all_.size(); ++i) {
    d[i] = all_[i]->LowerBound(p);
    if (d[i] < d[nearest]) nearest = i;
  }
  const double cutoff = all_[nearest]->Value(p) + 0.1;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < all_.size(); ++i) {
    d[i] = d[i] < cutoff ? all_[i]->Value(p) : std::numeric_limits<double>::infinity();
    best = std::min(best, d[i]);
  }
  double wsum = 0, esum = 0;
  for (size_t i = 0; i < all_.size(); ++i) {
    if (d[i] - best > 0.1) continue;
    const double w = std::exp(-(d[i] - best) / 0.01);
    wsum += w;
    esum += w * all_[i]->edge;
  }
  return esum / wsum;
}

void ImplicitBody::JointDistances(const Vec3& p, std::array<double, kNumJoints>* d) const {
  d->fill(std::numeric_limits<double>::infinity());
  for (const Prim* q : all_) (*d)[q->joint] = std::min((*d)[q->joint], q->Value(p));
}

}  // namespace aura
