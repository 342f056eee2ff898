#include "core/body/body_model.h"

#include <gtest/gtest.h>

#include "core/body/proportions.h"
#include "core/geometry/mesh_topology.h"
#include "core/geometry/self_intersection.h"
#include "tests/body/shared_model.h"

namespace aura {
namespace {

using testing_body::SharedCast;
using testing_body::SharedModel;

TEST(BodyModel, TemplateIsAClosedManifoldHumanSizedMesh) {
  const Body& t = SharedModel().Template();
  EXPECT_GE(t.skin.V.rows(), 6000);
  EXPECT_LE(t.skin.V.rows(), 8000);
  const MeshTopologyReport topo = AnalyzeTopology(t.skin);
  EXPECT_TRUE(topo.closed_manifold()) << topo.Describe();
  EXPECT_EQ(topo.components, 1);
  EXPECT_EQ(topo.euler_characteristic, 2) << "genus 0 expected";
  EXPECT_GT(EnclosedVolume(t.skin), 0);
  const auto pairs = FindSelfIntersections(t.skin, 100);
  EXPECT_TRUE(pairs.empty()) << pairs.size() << " intersecting pairs, first " << pairs[0].first
                             << "," << pairs[0].second;
  EXPECT_EQ(t.weights.NumVertices(), t.skin.V.rows());
}

TEST(BodyModel, HeadTopAtHeightAndSolesOnTheFloor) {
  const Body& t = SharedModel().Template();
  EXPECT_NEAR(t.skin.V.col(1).maxCoeff(), 1.78, 0.005);
  EXPECT_NEAR(t.skin.V.col(1).minCoeff(), 0.0, 0.002);
  // The highest vertex is above the head joint, the lowest ones are under the feet.
  int top = 0, bottom = 0;
  t.skin.V.col(1).maxCoeff(&top);
  t.skin.V.col(1).minCoeff(&bottom);
  EXPECT_EQ(t.weights.DominantJoint(top), kHead);
  const int foot = t.weights.DominantJoint(bottom);
  EXPECT_TRUE(foot == kLeftAnkle || foot == kRightAnkle || foot == kLeftFoot || foot == kRightFoot)
      << kJointNames[foot];
}

TEST(BodyModel, CastHasTemplateTopologyAndRequestedHeightAndMass) {
  const Body& t = SharedModel().Template();
  const std::vector<BodyShape> shapes = BuiltInCast();
  const std::vector<Body>& cast = SharedCast();
  ASSERT_EQ(cast.size(), shapes.size());
  for (size_t i = 0; i < cast.size(); ++i) {
    const Body& b = cast[i];
    SCOPED_TRACE(b.name);
    EXPECT_EQ(b.name, shapes[i].name);
    ASSERT_EQ(b.skin.V.rows(), t.skin.V.rows());
    EXPECT_TRUE(b.skin.F == t.skin.F);
    EXPECT_TRUE(b.weights.joints == t.weights.joints);
    EXPECT_TRUE(b.weights.weights == t.weights.weights);
    EXPECT_NEAR(b.height_m, shapes[i].height_m, 0.01);
    EXPECT_NEAR(MeasuredHeight(b.skin), b.height_m, 1e-12);
    EXPECT_NEAR(b.mass_kg, shapes[i].mass_kg, 0.02 * shapes[i].mass_kg);
    EXPECT_NEAR(b.mass_kg, kBodyDensity * EnclosedVolume(b.skin), 1e-9);
    EXPECT_NEAR(b.skin.V.col(1).minCoeff(), 0.0, 0.003);
    EXPECT_TRUE(b.skeleton.rest_positions == SkeletonForShape(shapes[i]).rest_positions);
    const MeshTopologyReport topo = AnalyzeTopology(b.skin);
    EXPECT_TRUE(topo.closed_manifold()) << topo.Describe();
    const auto pairs = FindSelfIntersections(b.skin, 100);
    EXPECT_TRUE(pairs.empty()) << pairs.size() << " self-intersecting face pairs";
    for (size_t k = 0; k < std::min<size_t>(pairs.size(), 3); ++k) {
      const int va = b.skin.F(pairs[k].first, 0), vb = b.skin.F(pairs[k].second, 0);
      std::printf("  pair near %s / %s at (%.3f %.3f %.3f)\n", kJointNames[b.weights.DominantJoint(va)].data(),
                  kJointNames[b.weights.DominantJoint(vb)].data(), b.skin.V(va, 0), b.skin.V(va, 1), b.skin.V(va, 2));
    }
    std::printf("%-14s height %.4f m  mass %.2f kg  volume %.5f m^3  self-intersections %zu\n",
                b.name.c_str(), b.height_m, b.mass_kg, EnclosedVolume(b.skin), pairs.size());
  }
}

TEST(BodyModel, BodyForSkeletonHasExactlyTheTargetJoints) {
  // A different actor: long legs, short arms, wide shoulders, forearms raised 30 degrees
  // further toward a T-pose and everything shifted 5 cm, as a BVH skeleton might be.
  BodyShape actor{.name = "actor", .height_m = 1.70, .mass_kg = 68, .shoulder_width = 1.1,
                  .arm_length = 0.92, .leg_length = 1.08};
  Skeleton target = SkeletonForShape(actor);
  const Eigen::AngleAxisd raise(-0.5, Eigen::Vector3d::UnitZ());
  for (int side = 0; side < 2; ++side) {
    const int shoulder = side == 0 ? kLeftShoulder : kRightShoulder;
    const Eigen::Vector3d pivot = target.rest_positions.row(shoulder).transpose();
    const Eigen::Matrix3d r = (side == 0 ? raise : raise.inverse()).toRotationMatrix();
    for (int j = 0; j < kNumJoints; ++j) {
      int k = j;
      while (k >= 0 && k != shoulder) k = kJointParents[k];
      if (k != shoulder || j == shoulder) continue;
      target.rest_positions.row(j) = (pivot + r * (target.rest_positions.row(j).transpose() - pivot)).transpose();
    }
  }
  target.rest_positions.rowwise() += Eigen::RowVector3d(0.05, 0.0, -0.05);

  const BodyShape girth{.name = "actor_body", .height_m = 1.70, .mass_kg = 68};
  const Body b = SharedModel().MakeBodyForSkeleton(target, girth);
  EXPECT_TRUE(b.skeleton.rest_positions == target.rest_positions);
  for (int j = 1; j < kNumJoints; ++j) EXPECT_DOUBLE_EQ(b.skeleton.BoneLength(j), target.BoneLength(j));
  EXPECT_TRUE(b.skin.F == SharedModel().Template().skin.F);
  EXPECT_NEAR(b.mass_kg, 68, 0.02 * 68);
  EXPECT_NEAR(b.height_m, 1.70, 0.02);
  const MeshTopologyReport topo = AnalyzeTopology(b.skin);
  EXPECT_TRUE(topo.closed_manifold()) << topo.Describe();
  EXPECT_TRUE(FindSelfIntersections(b.skin, 10).empty());
  // The skin follows the raised arm: the wrist's skin vertices sit around the target wrist.
  const Body& t = SharedModel().Template();
  double max_dist = 0;
  for (int v = 0; v < t.skin.V.rows(); ++v) {
    if (t.weights.DominantJoint(v) != kLeftElbow) continue;
    const Eigen::Vector3d p = b.skin.V.row(v).transpose();
    const Eigen::Vector3d e = target.rest_positions.row(kLeftElbow).transpose();
    const Eigen::Vector3d w = target.rest_positions.row(kLeftWrist).transpose();
    const double s = std::clamp((p - e).dot(w - e) / (w - e).squaredNorm(), 0.0, 1.0);
    max_dist = std::max(max_dist, (p - (e + s * (w - e))).norm());
  }
  EXPECT_LT(max_dist, 0.06) << "forearm skin is not around the target forearm bone";
}

}  // namespace
}  // namespace aura
