#include "core/body/body_model.h"

#include <cassert>
#include <chrono>
#include <cmath>
#include <string>

#include <Eigen/Geometry>
#include <tbb/parallel_for.h>

#include "core/body/implicit_body.h"
#include "core/body/proportions.h"
#include "core/body/template_skin.h"
#include "core/body/template_weights.h"
#include "core/geometry/mesh_topology.h"

namespace aura {
namespace {

using Vec3 = Eigen::Vector3d;

// The bone whose direction and length a joint's affine map follows: the joint to its
// representative child, or for a leaf its parent to itself.
int RepresentativeChild(int j) {
  switch (j) {
    case kPelvis: return kSpine1;
    case kSpine3: return kNeck;
    case kLeftWrist: return kLeftMiddle1;
    case kRightWrist: return kRightMiddle1;
    default: break;
  }
  for (int c = j + 1; c < kNumJoints; ++c)
    if (kJointParents[c] == j) return c;
  return -1;
}

// Affine map of the template's joint j onto the target's (see body_model.h).
Eigen::Affine3d BoneMap(const Skeleton& from, const Skeleton& to, int j, double across) {
  auto P = [](const Skeleton& s, int k) -> Vec3 { return s.rest_positions.row(k).transpose(); };
  const int c = RepresentativeChild(j);
  const int a = c >= 0 ? j : kJointParents[j], b = c >= 0 ? c : j;
  const Vec3 d_from = P(from, b) - P(from, a), d_to = P(to, b) - P(to, a);
  Eigen::Matrix3d linear = across * Eigen::Matrix3d::Identity();
  if (d_from.norm() > 1e-6 && d_to.norm() > 1e-6) {
    const Vec3 u = d_from.normalized();
    const double along = d_to.norm() / d_from.norm();
    const Eigen::Matrix3d stretch = across * Eigen::Matrix3d::Identity() + (along - across) * u * u.transpose();
    const Eigen::Matrix3d rot = Eigen::Quaterniond::FromTwoVectors(d_from, d_to).toRotationMatrix();
    linear = rot * stretch;
  }
  Eigen::Affine3d m = Eigen::Affine3d::Identity();
  m.linear() = linear;
  m.translation() = P(to, j) - linear * P(from, j);
  return m;
}

}  // namespace

double MeasuredHeight(const TriMesh& skin) { return skin.V.col(1).maxCoeff() - skin.V.col(1).minCoeff(); }

BodyModel BodyModel::Build(const Progress& progress) {
  auto report = [&](std::string_view s) {
    if (progress) progress(s);
  };
  const auto t0 = std::chrono::steady_clock::now();
  BodyModel model;
  model.template_shape_ = BuiltInCast().front();
  const BodyShape& shape = model.template_shape_;
  Body& t = model.template_;
  t.name = "template_" + shape.name;
  t.skeleton = SkeletonForShape(shape);
  const ImplicitBody implicit(t.skeleton, shape, BodyGirth{}, shape.height_m, 0.0);
  t.skin = MeshTemplateSkin(implicit, TemplateSkinOptions{}, progress);
  t.weights = ComputeTemplateWeights(t.skin, implicit);
  model.neighbours_.resize(t.skin.V.rows());
  for (int f = 0; f < t.skin.F.rows(); ++f)
    for (int i = 0; i < 3; ++i) model.neighbours_[t.skin.F(f, i)].push_back(t.skin.F(f, (i + 1) % 3));
  t.height_m = MeasuredHeight(t.skin);
  t.mass_kg = kBodyDensity * EnclosedVolume(t.skin);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  report("template built in " + std::to_string(secs) + " s: " + std::to_string(t.skin.V.rows()) +
         " vertices, height " + std::to_string(t.height_m) + " m, mass " + std::to_string(t.mass_kg) + " kg");
  return model;
}

Body BodyModel::MakeBody(const BodyShape& shape) const {
  assert(ValidateBodyShape(shape).empty());
  Body body = Make(SkeletonForShape(shape), shape, shape.height_m, 0.0);
  body.name = shape.name;
  return body;
}

Body BodyModel::MakeBodyForSkeleton(const Skeleton& target, const BodyShape& girth_from) const {
  const double ankle_y = 0.5 * (target.rest_positions(kLeftAnkle, 1) + target.rest_positions(kRightAnkle, 1));
  // Stature unit from the template's fractions: head joint 0.895 H, ankle 0.045 H.
  const double unit = (target.rest_positions(kHead, 1) - ankle_y) / (kHeadJointStatureFraction - 0.045);
  Body body = Make(target, girth_from, unit, ankle_y - 0.045 * unit);
  body.name = girth_from.name;
  return body;
}

Body BodyModel::Make(const Skeleton& skeleton, const BodyShape& shape, double unit, double sole_y) const {
  const Body& t = template_;
  const int nv = static_cast<int>(t.skin.V.rows());
  std::array<Eigen::Affine3d, kNumJoints> maps;
  const double across = unit / template_shape_.height_m;
  for (int j = 0; j < kNumJoints; ++j) maps[j] = BoneMap(t.skeleton, skeleton, j, across);
  Vertices carried(nv, 3);
  tbb::parallel_for(0, nv, [&](int v) {
    const Vec3 x = t.skin.V.row(v).transpose();
    Vec3 y = Vec3::Zero();
    for (int k = 0; k < SkinWeights::kMaxInfluences; ++k)
      y += t.weights.weights(v, k) * (maps[t.weights.joints(v, k)] * x);
    carried.row(v) = y.transpose();
  });

  Body body;
  body.skeleton = skeleton;
  body.weights = t.weights;
  body.skin.F = t.skin.F;
  body.skin.V.resize(nv, 3);
  // Umbrella vectors of the carried (fold-free) mesh, the relaxation's rest shape.
  Vertices delta(nv, 3);
  for (int v = 0; v < nv; ++v) {
    Eigen::RowVector3d mean = Eigen::RowVector3d::Zero();
    for (int u : neighbours_[v]) mean += carried.row(u);
    delta.row(v) = carried.row(v) - mean / static_cast<double>(neighbours_[v].size());
  }
  Vertices next(nv, 3);
  auto mass_at = [&](double g) {
    const ImplicitBody implicit(skeleton, shape, BodyGirth::FromGlobal(g), unit, sole_y);
    tbb::parallel_for(0, nv, [&](int v) {
      body.skin.V.row(v) = implicit.Project(carried.row(v).transpose()).transpose();
    });
    for (int it = 0; it < 3; ++it) {  // tangential relaxation on the surface (body_model.h)
      tbb::parallel_for(0, nv, [&](int v) {
        Eigen::RowVector3d mean = Eigen::RowVector3d::Zero();
        for (int u : neighbours_[v]) mean += body.skin.V.row(u);
        const Vec3 x = body.skin.V.row(v).transpose();
        const Vec3 d = (mean / static_cast<double>(neighbours_[v].size()) + delta.row(v)).transpose() - x;
        const Vec3 n = implicit.Gradient(x).normalized();
        next.row(v) = implicit.Project(x + 0.6 * (d - d.dot(n) * n)).transpose();
      });
      body.skin.V.swap(next);
    }
    return kBodyDensity * EnclosedVolume(body.skin);
  };
  // Secant on the global girth; mass grows roughly with its square.
  const double target_mass = shape.mass_kg;
  double g0 = 1, m0 = mass_at(g0);
  double g1 = g0 * std::sqrt(target_mass / m0), m1 = mass_at(g1);
  for (int it = 0; it < 6 && std::abs(m1 - target_mass) > 0.004 * target_mass; ++it) {
    const double slope = (m1 - m0) / (g1 - g0);
    double g2 = std::abs(slope) > 1e-9 ? g1 + (target_mass - m1) / slope : g1 * std::sqrt(target_mass / m1);
    g2 = std::clamp(g2, 0.6, 1.8);
    g0 = g1, m0 = m1;
    g1 = g2, m1 = mass_at(g1);
  }
  body.mass_kg = kBodyDensity * EnclosedVolume(body.skin);
  body.height_m = MeasuredHeight(body.skin);
  return body;
}

}  // namespace aura
