// Every bad frame a client can send gets INVALID_ARGUMENT naming the frame and the field;
// request order errors are FAILED_PRECONDITION.
#include "server/frame_validation.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "tests/server/test_server.h"

namespace aura::server {
namespace {

using testing::ValidFrame;

absl::Status Decode(const v1::SourceFrame& f, const SessionConfig* session = nullptr) {
  static SourceFrame out;
  return DecodeFrame(f, session, &out);
}

void ExpectInvalid(const v1::SourceFrame& f, const std::string& fragment) {
  absl::Status s = Decode(f);
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument) << s;
  EXPECT_NE(std::string(s.message()).find(fragment), std::string::npos) << s.message();
}

v1::SourceFrame KinectFrame(int count) {
  v1::SourceFrame f = ValidFrame(3);
  f.mutable_source_b()->clear_rotations();
  f.mutable_source_b()->set_layout(v1::KINECT_V2_25);
  for (int i = 0; i < count; ++i) f.mutable_source_b()->add_joint_positions()->set_y(0.05 * i);
  return f;
}

TEST(FrameValidation, AcceptsAValidFrame) {
  SourceFrame out;
  ASSERT_TRUE(DecodeFrame(ValidFrame(7), nullptr, &out).ok());
  EXPECT_EQ(out.frame_number, 7u);
  EXPECT_EQ(out.sources[1].pose.root_position.x(), 0.5);
}

TEST(FrameValidation, NormalisesQuaternionsWithinTolerance) {
  v1::SourceFrame f = ValidFrame(1);
  f.mutable_source_a()->mutable_rotations(3)->set_w(1.0008);
  SourceFrame out;
  ASSERT_TRUE(DecodeFrame(f, nullptr, &out).ok());
  EXPECT_NEAR(out.sources[0].pose.local_rotations[3].norm(), 1.0, 1e-15);
}

TEST(FrameValidation, RejectsQuaternionNormBeyondTolerance) {
  v1::SourceFrame f = ValidFrame(12);
  f.mutable_source_a()->mutable_rotations(7)->set_w(1.8);
  absl::Status s = Decode(f);
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(s.message(),
            "frame 12: source_a.rotations[7]: quaternion norm 1.8 is not within 0.001 of 1");
}

TEST(FrameValidation, RejectsZeroQuaternion) {
  v1::SourceFrame f = ValidFrame(1);
  f.mutable_source_b()->mutable_rotations(0)->set_w(0);
  ExpectInvalid(f, "source_b.rotations[0]: quaternion norm 0");
}

TEST(FrameValidation, RejectsNaNRotation) {
  v1::SourceFrame f = ValidFrame(1);
  f.mutable_source_a()->mutable_rotations(51)->set_x(std::nan(""));
  ExpectInvalid(f, "frame 1: source_a.rotations[51]: (1, nan, 0, 0) is not finite");
}

TEST(FrameValidation, RejectsInfiniteRootPosition) {
  v1::SourceFrame f = ValidFrame(1);
  f.mutable_source_b()->mutable_root_position()->set_z(
      std::numeric_limits<double>::infinity());
  ExpectInvalid(f, "source_b.root_position.z: inf is not finite");
}

TEST(FrameValidation, RejectsAbsurdPosition) {
  v1::SourceFrame f = ValidFrame(1);
  f.mutable_source_a()->mutable_root_position()->set_y(1e9);
  ExpectInvalid(f, "source_a.root_position.y: 1e+09 m is beyond");
}

TEST(FrameValidation, RejectsWrongRotationCount) {
  v1::SourceFrame f = ValidFrame(4);
  f.mutable_source_a()->mutable_rotations()->RemoveLast();
  ExpectInvalid(f, "frame 4: source_a.rotations: has 51 quaternions, expected 52");
  v1::SourceFrame big = ValidFrame(4);
  for (int i = 0; i < 1000; ++i) big.mutable_source_b()->add_rotations()->set_w(1);
  ExpectInvalid(big, "source_b.rotations: has 1052 quaternions");
}

TEST(FrameValidation, RejectsMissingPose) {
  v1::SourceFrame f = ValidFrame(2);
  f.clear_source_b();
  ExpectInvalid(f, "source_b.rotations: neither rotations nor joint_positions is set");
}

TEST(FrameValidation, RejectsBothRotationsAndPositions) {
  v1::SourceFrame f = ValidFrame(2);
  f.mutable_source_a()->set_layout(v1::CANONICAL_52);
  f.mutable_source_a()->add_joint_positions();
  ExpectInvalid(f, "rotations and joint_positions are both set");
}

TEST(FrameValidation, AcceptsCaptureRigPositions) {
  SourceFrame out;
  ASSERT_TRUE(DecodeFrame(KinectFrame(25), nullptr, &out).ok());
  EXPECT_EQ(out.sources[1].kind, SourcePoseInput::Kind::kJointPositions);
  EXPECT_EQ(out.sources[1].num_positions, 25);
}

TEST(FrameValidation, RejectsWrongPositionCountForLayout) {
  ExpectInvalid(KinectFrame(24), "source_b.joint_positions: has 24 positions, layout "
                                 "KINECT_V2_25 has 25");
}

TEST(FrameValidation, RejectsPositionsWithoutLayout) {
  v1::SourceFrame f = KinectFrame(25);
  f.mutable_source_b()->set_layout(v1::JOINT_LAYOUT_UNSPECIFIED);
  ExpectInvalid(f, "source_b.layout: joint_positions need a layout");
  ExpectInvalid(f, "got JOINT_LAYOUT_UNSPECIFIED");
  f.mutable_source_b()->set_layout(static_cast<v1::JointLayout>(99));
  ExpectInvalid(f,
                "source_b.layout: joint_positions need a layout (CANONICAL_52, KINECT_V2_25 "
                "or AZURE_KINECT_32), got unknown value 99");
}

TEST(FrameValidation, RejectsNaNPosition) {
  v1::SourceFrame f = KinectFrame(25);
  f.mutable_source_b()->mutable_joint_positions(9)->set_x(std::nan(""));
  ExpectInvalid(f, "source_b.joint_positions[9].x: nan is not finite");
}

TEST(FrameValidation, RejectsLayoutDifferentFromSessionDescription) {
  SessionConfig session;
  session.sources[1].skeleton.emplace();
  session.sources[1].skeleton->layout = JointLayout::kAzureKinect32;
  session.sources[1].skeleton->rest_positions.resize(32);
  absl::Status s = Decode(KinectFrame(25), &session);
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(std::string(s.message()).find("source_b.layout: KINECT_V2_25 differs"),
            std::string::npos)
      << s;
}

TEST(RequestOrder, FrameBeforeSessionIsFailedPrecondition) {
  absl::Status s = CheckRequestOrder(false, 0, testing::FrameRequest(5));
  EXPECT_EQ(s.code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_NE(std::string(s.message()).find("frame 5 arrived before the session"),
            std::string::npos);
}

TEST(RequestOrder, SecondSessionIsFailedPrecondition) {
  absl::Status s = CheckRequestOrder(true, 3, testing::SessionRequest());
  EXPECT_EQ(s.code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_NE(std::string(s.message()).find("request 3: a second session"), std::string::npos);
}

TEST(RequestOrder, EmptyRequestIsInvalidArgument) {
  EXPECT_EQ(CheckRequestOrder(true, 1, v1::RetargetRequest()).code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_TRUE(CheckRequestOrder(false, 0, testing::SessionRequest()).ok());
  EXPECT_TRUE(CheckRequestOrder(true, 1, testing::FrameRequest(0)).ok());
}

}  // namespace
}  // namespace aura::server
