#include "core/ik/pose_blend.h"

#include <gtest/gtest.h>

#include "core/ik/so3.h"

namespace aura::ik {
namespace {

TEST(BlendPoses, EndpointsAndMidpoint) {
  Pose a, b;
  a.root_position = {0, 1, 0};
  b.root_position = {2, 1, 4};
  b.local_rotations[kLeftElbow] = ExpQuaternion(Eigen::Vector3d(0, 0.8, 0));
  // Same rotation as b's with the opposite quaternion sign: slerp must take the short arc.
  a.local_rotations[kHead] = Eigen::Quaterniond(-1, 0, 0, 0);
  Pose out;
  BlendPoses(a, b, 0.0, &out);
  EXPECT_LT((out.root_position - a.root_position).norm(), 1e-15);
  BlendPoses(a, b, 1.0, &out);
  EXPECT_LT(out.local_rotations[kLeftElbow].angularDistance(b.local_rotations[kLeftElbow]),
            1e-12);
  BlendPoses(a, b, 0.25, &out);
  EXPECT_LT((out.root_position - Eigen::Vector3d(0.5, 1, 1)).norm(), 1e-15);
  EXPECT_NEAR(LogQuaternion(out.local_rotations[kLeftElbow]).y(), 0.2, 1e-12);
  EXPECT_LT(out.local_rotations[kHead].angularDistance(Eigen::Quaterniond::Identity()), 1e-12);
}

TEST(So3, ExpLogRoundTrip) {
  for (const Eigen::Vector3d& w : {Eigen::Vector3d(0.1, -2.0, 0.5), Eigen::Vector3d(1e-9, 0, 0),
                                  Eigen::Vector3d(0, 0, 3.0)}) {
    EXPECT_LT((LogQuaternion(ExpQuaternion(w)) - w).norm(), 1e-12);
  }
}

}  // namespace
}  // namespace aura::ik
