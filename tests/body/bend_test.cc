// LBS of the template at 90 degree bends of elbow, knee and shoulder. Criteria (each catches
// a classic weight defect): (1) no edge of the skin stretches beyond 3x or shrinks below 1/3
// (tearing / collapse where weights jump); (2) the limb does not pinch: skin vertices around
// the bent joint keep at least 45% of their rest distance to the joint centre (the LBS
// "collapsing elbow" pulls them onto the joint); (3) the enclosed volume changes by < 3%;
// (4) self-intersections near the joint are counted and must be few (a 90 degree LBS elbow
// compresses its inner side, so only a handful of folded face pairs are tolerated).
#include <gtest/gtest.h>

#include <numbers>

#include "core/geometry/mesh_topology.h"
#include "core/geometry/self_intersection.h"
#include "core/skinning/linear_blend.h"
#include "tests/body/shared_model.h"

namespace aura {
namespace {

using testing_body::SharedModel;

struct BendCase {
  int joint;
  Eigen::Vector3d axis;  // in the parent's frame (= world at rest)
};

void CheckBend(const BendCase& c) {
  const Body& t = SharedModel().Template();
  SCOPED_TRACE(std::string(kJointNames[c.joint]));
  Pose pose = Pose::Rest(t.skeleton);
  pose.local_rotations[c.joint] = Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2, c.axis.normalized()));
  JointTransforms jt;
  ForwardKinematics(t.skeleton, pose, &jt);
  SkinningTransforms st;
  ComputeSkinningTransforms(t.skeleton, jt, &st);
  TriMesh posed{.V = Vertices(), .F = t.skin.F};
  SkinVertices(t.weights, st, t.skin.V, &posed.V);

  double max_ratio = 0, min_ratio = 1e9;
  for (int f = 0; f < t.skin.F.rows(); ++f) {
    for (int i = 0; i < 3; ++i) {
      const int a = t.skin.F(f, i), b = t.skin.F(f, (i + 1) % 3);
      const double r = (posed.V.row(a) - posed.V.row(b)).norm() / (t.skin.V.row(a) - t.skin.V.row(b)).norm();
      max_ratio = std::max(max_ratio, r);
      min_ratio = std::min(min_ratio, r);
    }
  }
  EXPECT_LT(max_ratio, 3.0);
  EXPECT_GT(min_ratio, 1.0 / 3.0);

  // Pinch: vertices within 1.5 x the joint's rest skin radius of the joint centre.
  const Eigen::Vector3d centre = t.skeleton.rest_positions.row(c.joint).transpose();
  const Eigen::VectorXd rest_dist = (t.skin.V.rowwise() - centre.transpose()).rowwise().norm();
  const double radius = rest_dist.minCoeff();
  double worst = 1e9;
  for (int v = 0; v < t.skin.V.rows(); ++v) {
    if (rest_dist[v] > 1.5 * radius) continue;
    worst = std::min(worst, (posed.V.row(v) - centre.transpose()).norm() / rest_dist[v]);
  }
  EXPECT_GT(worst, 0.45);

  const double vol_change = EnclosedVolume(posed) / EnclosedVolume(t.skin) - 1;
  EXPECT_LT(std::abs(vol_change), 0.03);
  const auto pairs = FindSelfIntersections(posed, 1000);
  std::printf("%-15s edge ratio [%.2f, %.2f]  pinch %.2f  volume %+.2f%%  self-intersecting pairs %zu\n",
              std::string(kJointNames[c.joint]).c_str(), min_ratio, max_ratio, worst, 100 * vol_change,
              pairs.size());
  EXPECT_LE(pairs.size(), 20u);
}

TEST(Bend90, LeftElbowFlexesForward) {
  // Arm direction at rest is (cos 40, -sin 40, 0); flexion swings the forearm toward +Z.
  const Eigen::Vector3d arm(std::cos(0.698), -std::sin(0.698), 0);
  CheckBend({kLeftElbow, Eigen::Vector3d::UnitZ().cross(arm)});
}
TEST(Bend90, RightKneeFlexesBackward) { CheckBend({kRightKnee, Eigen::Vector3d::UnitX()}); }
TEST(Bend90, LeftShoulderRaisesArmForward) {
  const Eigen::Vector3d arm(std::cos(0.698), -std::sin(0.698), 0);
  CheckBend({kLeftShoulder, Eigen::Vector3d::UnitZ().cross(arm)});
}

}  // namespace
}  // namespace aura
