#include "core/motion/bvh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "core/motion/bvh_pose.h"
#include "tests/motion/test_skeletons.h"

namespace aura {
namespace {

// CRLF, tabs and spaces, trailing blanks, a 6-channel non-root joint, an End Site, a '+' sign.
constexpr char kSmall[] =
    "HIERARCHY\r\n"
    "ROOT Hips\r\n"
    "{\r\n"
    "\tOFFSET 0 0 0   \r\n"
    "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\r\n"
    "\tJOINT Left Leg\r\n"
    "\t{\r\n"
    "    OFFSET 1.5 -2 +0.25\t\r\n"
    "\t\tCHANNELS 6 Yrotation Xposition Yposition Zposition Xrotation Zrotation\r\n"
    "\t\tEnd Site\r\n"
    "\t\t{\r\n"
    "\t\t\tOFFSET 0 -3 0\r\n"
    "\t\t}\r\n"
    "\t}\r\n"
    "}\r\n"
    "MOTION\r\n"
    "Frames: 2\r\n"
    "Frame Time: .0083333\r\n"
    "1 2 3 10 20 30 0 0.5 0 0 0 0\r\n"
    "4 5 6 0 0 90 45 0 0 0 0 0   \r\n"
    "\r\n";

TEST(Bvh, ReadsRealWorldFormatting) {
  absl::StatusOr<BvhClip> clip = ParseBvh(kSmall, "small.bvh");
  ASSERT_TRUE(clip.ok()) << clip.status();
  ASSERT_EQ(clip->joints.size(), 2u);
  EXPECT_EQ(clip->joints[1].name, "Left Leg");
  EXPECT_EQ(clip->joints[1].parent, 0);
  EXPECT_EQ(clip->joints[1].offset, Eigen::Vector3d(1.5, -2, 0.25));
  EXPECT_EQ(clip->joints[1].first_channel, 6);
  EXPECT_EQ(clip->joints[1].channels[0], BvhChannel::kYrotation);
  EXPECT_TRUE(clip->joints[1].has_end_site);
  EXPECT_EQ(clip->joints[1].end_site, Eigen::Vector3d(0, -3, 0));
  EXPECT_DOUBLE_EQ(clip->frame_time_s, 0.0083333);
  ASSERT_EQ(clip->NumFrames(), 2);
  EXPECT_EQ(clip->frames(1, 5), 90);
  EXPECT_TRUE(clip->warnings.empty());

  BvhLocalPose local;
  EvaluateBvhFrame(*clip, 0, &local);
  EXPECT_TRUE(local.translation[0].isApprox(Eigen::Vector3d(1, 2, 3)));
  // Position channels on a non-root joint move it away from its offset (Xposition = 0.5).
  EXPECT_TRUE(local.translation[1].isApprox(Eigen::Vector3d(2.0, -2, 0.25)));
  const double d = std::numbers::pi / 180;
  const Eigen::Quaterniond zxy = Eigen::AngleAxisd(10 * d, Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(20 * d, Eigen::Vector3d::UnitX()) *
                                 Eigen::AngleAxisd(30 * d, Eigen::Vector3d::UnitY());
  EXPECT_LT(local.rotation[0].angularDistance(zxy), 1e-12);
  BvhWorldPose world;
  EvaluateBvhFrame(*clip, 1, &local);
  BvhForwardKinematics(*clip, local, &world);
  // Root turned 90 degrees about Y: the child's offset (1.5, -2, 0.25) -> (0.25, -2, -1.5).
  EXPECT_TRUE(world.position[1].isApprox(Eigen::Vector3d(4.25, 3, 4.5), 1e-12));
  // End Site: the leg's own Y rotation of 45 degrees does not move a point on its Y axis.
  EXPECT_TRUE(BvhEndSitePosition(*clip, world, 1).isApprox(Eigen::Vector3d(4.25, 0, 4.5), 1e-12));
  EXPECT_NEAR(BvhLowestHeight(*clip, world), 0, 1e-12);  // that End Site is the lowest point

  // At rest the End Site hangs 2 + 3 units below the root.
  BvhRestPose(*clip, &local);
  BvhForwardKinematics(*clip, local, &world);
  EXPECT_NEAR(BvhLowestHeight(*clip, world), -5, 1e-12);
}

TEST(Bvh, HeaderFrameCountOffByOneIsAWarning) {
  std::string text = kSmall;
  text.replace(text.find("Frames: 2"), 9, "Frames: 3");
  absl::StatusOr<BvhClip> clip = ParseBvh(text, "short.bvh");
  ASSERT_TRUE(clip.ok()) << clip.status();
  EXPECT_EQ(clip->NumFrames(), 2);
  ASSERT_EQ(clip->warnings.size(), 1u);
  EXPECT_NE(clip->warnings[0].find("header says 3 frames but 2"), std::string::npos);
}

// Each broken variant must fail with the file name and the right line number.
TEST(Bvh, BrokenFilesFailWithFileAndLine) {
  struct Case {
    std::string from, to, expect;
  };
  const std::vector<Case> cases = {
      {"\t\t}\r\n\t}\r\n}", "\t\t}\r\n\t}\r\n",
       "broken.bvh:16: unbalanced braces"},  // root never closed
      {"OFFSET 1.5 -2", "OFFSET 1.5x -2", "broken.bvh:8: bad number '1.5x'"},
      {"4 5 6 0 0 90 45 0 0 0 0 0", "4 5 6 0 0 90 45 0 0 0 0", "broken.bvh:20: frame 1 has 11"},
      {"Xrotation Zrotation", "Xrotation Qrotation", "broken.bvh:9: unknown channel 'Qrotation'"},
      {"1 2 3 10", "1 2 3 1O", "broken.bvh:19: bad number '1O'"},
      {"Frames: 2", "Frames: 9", "header says 9 frames"},
      {"}\r\nMOTION", "}\r\n}\r\nMOTION", "broken.bvh:16: unbalanced braces: '}' without"},
  };
  for (const Case& c : cases) {
    std::string text = kSmall;
    ASSERT_NE(text.find(c.from), std::string::npos) << c.from;
    text.replace(text.find(c.from), c.from.size(), c.to);
    absl::StatusOr<BvhClip> clip = ParseBvh(text, "broken.bvh");
    ASSERT_FALSE(clip.ok()) << c.expect;
    EXPECT_EQ(clip.status().code(), absl::StatusCode::kInvalidArgument);
    EXPECT_NE(clip.status().message().find(c.expect), std::string::npos)
        << clip.status().message() << "  wanted: " << c.expect;
  }
}

TEST(Bvh, WriteThenReadIsIdentical) {
  std::mt19937 rng(7);
  const Skeleton skeleton = testing::TestSkeleton(false);
  std::vector<Pose> poses;
  for (int f = 0; f < 5; ++f) poses.push_back(testing::RandomPose(skeleton, rng, 1.0));
  BvhClip clip = testing::CanonicalBvh(skeleton, poses, 100.0 / 3);  // awkward decimals
  clip.joints[3].channels.push_back(BvhChannel::kYposition);  // a position on a non-root joint
  for (size_t j = 4; j < clip.joints.size(); ++j) ++clip.joints[j].first_channel;
  Eigen::MatrixXd frames(clip.frames.rows(), clip.frames.cols() + 1);
  const int at = clip.joints[3].first_channel + 3;
  frames << clip.frames.leftCols(at), Eigen::VectorXd::Constant(5, 0.1),
      clip.frames.rightCols(clip.frames.cols() - at);
  clip.frames = frames;
  ASSERT_TRUE(ValidateBvhClip(clip).ok()) << ValidateBvhClip(clip);

  absl::StatusOr<std::string> text = WriteBvh(clip);
  ASSERT_TRUE(text.ok()) << text.status();
  absl::StatusOr<BvhClip> back = ParseBvh(*text, "round_trip.bvh");
  ASSERT_TRUE(back.ok()) << back.status();
  ASSERT_EQ(back->joints.size(), clip.joints.size());
  for (size_t j = 0; j < clip.joints.size(); ++j) {
    EXPECT_EQ(back->joints[j].name, clip.joints[j].name);
    EXPECT_EQ(back->joints[j].parent, clip.joints[j].parent);
    EXPECT_EQ(back->joints[j].offset, clip.joints[j].offset);  // bit-exact
    EXPECT_EQ(back->joints[j].channels, clip.joints[j].channels);
    EXPECT_EQ(back->joints[j].first_channel, clip.joints[j].first_channel);
    EXPECT_EQ(back->joints[j].has_end_site, clip.joints[j].has_end_site);
    EXPECT_EQ(back->joints[j].end_site, clip.joints[j].end_site);
  }
  EXPECT_EQ(back->frame_time_s, clip.frame_time_s);
  EXPECT_EQ(back->frames, clip.frames);
  EXPECT_TRUE(back->warnings.empty());
}

TEST(Bvh, WriterRejectsInconsistentClip) {
  absl::StatusOr<BvhClip> clip = ParseBvh(kSmall, "small.bvh");
  ASSERT_TRUE(clip.ok());
  clip->frames.conservativeResize(Eigen::NoChange, 11);
  EXPECT_FALSE(WriteBvh(*clip).ok());
}

}  // namespace
}  // namespace aura
