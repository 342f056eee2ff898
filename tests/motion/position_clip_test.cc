#include "core/motion/position_clip.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "core/skeleton/joints.h"
#include "tests/motion/test_skeletons.h"

namespace aura {
namespace {

namespace fs = std::filesystem;

class PositionCsvTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("aura_position_csv_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  // The error message of reading `text`, "" if it reads.
  std::string ErrorOf(const std::string& text) {
    absl::StatusOr<PositionClip> clip = ReadPositionCsv(Write("bad.csv", text));
    EXPECT_FALSE(clip.ok());
    if (clip.ok()) return "";
    EXPECT_EQ(clip.status().code(), absl::StatusCode::kInvalidArgument);
    return std::string(clip.status().message());
  }

  fs::path dir_;
};

TEST_F(PositionCsvTest, WrittenClipsReadBackWithTheirLayoutAndFrameTime) {
  const Skeleton skeleton = testing::TestSkeleton(true);
  std::mt19937 rng(3);
  std::vector<Pose> poses;
  for (int f = 0; f < 5; ++f) {
    poses.push_back(testing::RandomPose(skeleton, rng, 0.5));
    poses.back().root_position = Eigen::Vector3d(0.1 * f, 0.95, -0.2);
  }
  for (const PositionLayout* layout : BuiltInPositionLayouts()) {
    const PositionClip clip = PositionClipFromPoses(*layout, skeleton, poses, 1.0 / 30);
    const std::string path = (dir_ / (layout->name + ".csv")).string();
    ASSERT_TRUE(WritePositionCsv(clip, path).ok());
    absl::StatusOr<PositionClip> back = ReadPositionCsv(path);
    ASSERT_TRUE(back.ok()) << back.status();
    EXPECT_EQ(back->layout, layout);
    EXPECT_NEAR(back->frame_time_s, 1.0 / 30, 1e-6);
    EXPECT_TRUE(back->warnings.empty());
    ASSERT_EQ(back->frames.size(), poses.size());
    JointTransforms fk;
    for (size_t f = 0; f < poses.size(); ++f) {
      ForwardKinematics(skeleton, poses[f], &fk);
      for (size_t j = 0; j < layout->canonical.size(); ++j) {
        if (layout->canonical[j] < 0) {
          EXPECT_TRUE(back->frames[f].row(j).hasNaN()) << layout->joint_names[j];
          continue;
        }
        // Six decimals in the file: micrometres.
        EXPECT_LT((back->frames[f].row(j).transpose() - fk.world_position[layout->canonical[j]]).norm(),
                  2e-6)
            << layout->name << " " << layout->joint_names[j] << " frame " << f;
      }
    }
  }
}

TEST_F(PositionCsvTest, ReadsAnySubsetInAnyOrderWithUntrackedJointsAndAScale) {
  const std::string path = Write("kinect.csv",
                                 "# recorded by a test\r\n"
                                 "time_s,Head.y,Head.x,Head.z,SpineBase.x,SpineBase.y,SpineBase.z\r\n"
                                 "0.0, 1650, 10, 20, 0, 950, 0\r\n"
                                 "\r\n"
                                 "0.033,nan,10,20,1,951,2\r\n"
                                 "0.066,1651,,20,+1,951,2\r\n");
  absl::StatusOr<PositionClip> clip = ReadPositionCsv(path, 0.001);
  ASSERT_TRUE(clip.ok()) << clip.status();
  EXPECT_EQ(clip->layout, &KinectV2Layout());
  ASSERT_EQ(clip->frames.size(), 3u);
  const int head = 3, base = 0;  // Kinect v2 JointType order
  ASSERT_EQ(KinectV2Layout().joint_names[head], "Head");
  EXPECT_NEAR(clip->frames[0](head, 0), 0.010, 1e-12);
  EXPECT_NEAR(clip->frames[0](head, 1), 1.650, 1e-12);
  EXPECT_NEAR(clip->frames[0](head, 2), 0.020, 1e-12);
  EXPECT_NEAR(clip->frames[2](base, 0), 0.001, 1e-12);
  // A joint missing one coordinate is untracked as a whole; joints not in the header never
  // are tracked.
  EXPECT_TRUE(clip->frames[1].row(head).hasNaN());
  EXPECT_TRUE(std::isnan(clip->frames[2](head, 1)));
  EXPECT_TRUE(clip->frames[0].row(1).hasNaN());  // SpineMid
  EXPECT_NEAR(clip->frame_time_s, 0.033, 1e-9);
  // Azure Kinect's names select its layout.
  absl::StatusOr<PositionClip> azure =
      ReadPositionCsv(Write("azure.csv", "time_s,PELVIS.x,PELVIS.y,PELVIS.z\n0,0,1,0\n1,0,1,0\n"));
  ASSERT_TRUE(azure.ok()) << azure.status();
  EXPECT_EQ(azure->layout, &AzureKinectLayout());
}

TEST_F(PositionCsvTest, UnevenTimingIsAWarning) {
  absl::StatusOr<PositionClip> clip = ReadPositionCsv(Write(
      "uneven.csv", "time_s,Head.x,Head.y,Head.z\n0,0,1,0\n0.1,0,1,0\n0.2,0,1,0\n0.5,0,1,0\n"));
  ASSERT_TRUE(clip.ok()) << clip.status();
  EXPECT_NEAR(clip->frame_time_s, 0.1, 1e-12);
  ASSERT_EQ(clip->warnings.size(), 1u);
  EXPECT_NE(clip->warnings[0].find("1 of 3 frame steps"), std::string::npos) << clip->warnings[0];
}

TEST_F(PositionCsvTest, BrokenFilesGetErrorsThatSayWhereAndWhat) {
  EXPECT_NE(ErrorOf("").find("no header"), std::string::npos);
  EXPECT_NE(ErrorOf("t,Head.x,Head.y,Head.z\n").find(":1: the header must start with time_s"),
            std::string::npos);
  EXPECT_NE(ErrorOf("time_s,Head.x,Head.y,Head.w\n").find("column 4 (\"Head.w\")"),
            std::string::npos);
  EXPECT_NE(ErrorOf("time_s,Nose.x,Nose.y,Nose.z\n").find("\"Nose\" is in no built-in layout"),
            std::string::npos);
  EXPECT_NE(ErrorOf("time_s,Head.x,Head.y,Head.z,PELVIS.x,PELVIS.y,PELVIS.z\n")
                .find("mixes joints of different layouts"),
            std::string::npos);
  EXPECT_NE(ErrorOf("time_s,Head.x,Head.y,Head.z,Head.x\n").find("Head.x appears twice"),
            std::string::npos);
  EXPECT_NE(ErrorOf("time_s,Head.x,Head.y\n").find("Head lacks one of its x, y, z"),
            std::string::npos);
  const std::string header = "# comment\ntime_s,Head.x,Head.y,Head.z\n";
  EXPECT_NE(ErrorOf(header + "0,1,2\n").find(":3: 3 fields, the header has 4"), std::string::npos);
  EXPECT_NE(ErrorOf(header + "0,1,2,x3\n").find(":3: column 4 (\"x3\") is not a number"),
            std::string::npos);
  EXPECT_NE(ErrorOf(header + "0,1,2,inf\n").find("column 4"), std::string::npos);
  EXPECT_NE(ErrorOf(header + "0,1,2,3\n0,1,2,3\n").find(":4: time 0 s does not increase"),
            std::string::npos);
  EXPECT_NE(ErrorOf(header + "0,1,2,3\n").find("fewer than two frames"), std::string::npos);
  EXPECT_EQ(ReadPositionCsv((dir_ / "missing.csv").string()).status().code(),
            absl::StatusCode::kNotFound);
}

TEST(PositionLayouts, FoundByNameWithEitherSeparator) {
  ASSERT_TRUE(FindPositionLayout("kinect-v2").ok());
  EXPECT_EQ(*FindPositionLayout("kinect-v2"), &KinectV2Layout());
  EXPECT_EQ(*FindPositionLayout("Azure_Kinect"), &AzureKinectLayout());
  const absl::StatusOr<const PositionLayout*> none = FindPositionLayout("vicon");
  EXPECT_EQ(none.status().code(), absl::StatusCode::kNotFound);
  EXPECT_NE(std::string(none.status().message()).find("kinect_v2, azure_kinect"), std::string::npos);
}

}  // namespace
}  // namespace aura
