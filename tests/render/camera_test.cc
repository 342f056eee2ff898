#include "core/render/camera.h"

#include <gtest/gtest.h>

namespace aura::render {
namespace {

TEST(Camera, ViewNamesRoundTrip) {
  for (View v : {View::kFront, View::kSide, View::kBack, View::kTop, View::kThreeQuarter}) {
    ASSERT_TRUE(ParseView(ViewName(v)).has_value());
    EXPECT_EQ(*ParseView(ViewName(v)), v);
  }
  EXPECT_FALSE(ParseView("diagonal").has_value());
}

TEST(Camera, AxesFollowTheCharacterConventions) {
  // Front: the character's left (+X) is on the image right; its face (+Z) is nearest.
  const OrthoCamera front = CameraAxes(View::kFront);
  EXPECT_TRUE(front.right.isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_TRUE(front.toward.isApprox(Eigen::Vector3d::UnitZ()));
  // Side (from the left): the character faces image-left.
  const OrthoCamera side = CameraAxes(View::kSide);
  EXPECT_LT(side.right.dot(Eigen::Vector3d::UnitZ()), -0.99);
  // Top: the front is toward the image bottom.
  const OrthoCamera top = CameraAxes(View::kTop);
  EXPECT_LT(top.up.dot(Eigen::Vector3d::UnitZ()), -0.99);
  for (View v : {View::kFront, View::kSide, View::kBack, View::kTop, View::kThreeQuarter}) {
    const OrthoCamera c = CameraAxes(v);
    EXPECT_NEAR(c.right.cross(c.up).dot(c.toward), 1, 1e-12) << ViewName(v);  // right-handed
  }
}

TEST(Camera, FrameCentresAndFitsTheBox) {
  const Eigen::AlignedBox3d box(Eigen::Vector3d(1, 0, -1), Eigen::Vector3d(2, 4, 1));
  const OrthoCamera c = FrameCamera(View::kFront, box, 200, 100, 0.1);
  // Height 4 m limits: 80 free pixels / 4 m.
  EXPECT_DOUBLE_EQ(c.pixels_per_metre, 20);
  const Eigen::Vector3d centre = c.Project(Eigen::Vector3d(1.5, 2, 0));
  EXPECT_NEAR(centre.x(), 100, 1e-9);
  EXPECT_NEAR(centre.y(), 50, 1e-9);
  const Eigen::Vector3d top = c.Project(Eigen::Vector3d(1.5, 4, 0));
  EXPECT_NEAR(top.y(), 10, 1e-9);  // y grows downward
  EXPECT_GT(c.Project(Eigen::Vector3d(0, 0, 1)).z(), c.Project(Eigen::Vector3d(0, 0, -1)).z());
}

}  // namespace
}  // namespace aura::render
