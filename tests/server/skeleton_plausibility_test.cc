// A source skeleton description's proportions are checked when the session opens, before any
// body is built from it: degenerate skeletons fail at once, naming the field.
#include "server/skeleton_plausibility.h"

#include <chrono>

#include <gtest/gtest.h>

#include "server/session_validation.h"
#include "tests/server/test_server.h"

namespace aura::server {
namespace {

using testing::HumanSkeleton;
using testing::SessionRequest;

constexpr v1::JointLayout kLayouts[] = {v1::JOINT_LAYOUT_UNSPECIFIED, v1::CANONICAL_52,
                                        v1::KINECT_V2_25, v1::AZURE_KINECT_32};

v1::SessionOpen WithSourceA(const v1::SourceSkeletonDescription& d) {
  v1::SessionOpen s = SessionRequest().session();
  *s.mutable_source_a()->mutable_skeleton() = d;
  return s;
}

absl::Status Decode(const v1::SessionOpen& s) {
  static const auto registry = testing::FakeRegistry();
  SessionConfig c;
  StreamPolicy p;
  return DecodeSession(s, *registry, &c, &p);
}

void ExpectRejected(const v1::SourceSkeletonDescription& d, const std::string& fragment) {
  const absl::Status st = Decode(WithSourceA(d));
  EXPECT_EQ(st.code(), absl::StatusCode::kInvalidArgument) << st;
  EXPECT_NE(std::string(st.message()).find(fragment), std::string::npos) << st.message();
}

v1::SourceSkeletonDescription AllBones(double length_m) {
  v1::SourceSkeletonDescription d;
  for (int j = 0; j < kNumJoints; ++j) d.add_bone_lengths_m(j == 0 ? 0 : length_m);
  return d;
}

v1::SourceSkeletonDescription AllAtOrigin(v1::JointLayout layout) {
  v1::SourceSkeletonDescription d = HumanSkeleton(layout, 1.7);
  for (v1::Vec3& p : *d.mutable_rest_joint_positions()) p = v1::Vec3();
  return d;
}

// The three degenerate skeletons that used to reach the engine and fail there after seconds.
std::vector<std::pair<v1::SourceSkeletonDescription, std::string>> Degenerate() {
  return {
      {AllBones(0), "session.source_a.skeleton.bone_lengths_m[12] (neck): 0 m"},
      {AllAtOrigin(v1::CANONICAL_52),
       "session.source_a.skeleton.rest_joint_positions[12] (neck): at the same point as "
       "rest_joint_positions[9], a zero-length bone in the trunk"},
      {AllAtOrigin(v1::KINECT_V2_25),
       "session.source_a.skeleton.rest_joint_positions[2] (Neck): at the same point as "
       "rest_joint_positions[20]"},
      {AllAtOrigin(v1::AZURE_KINECT_32),
       "session.source_a.skeleton.rest_joint_positions[3] (NECK): at the same point as "
       "rest_joint_positions[2]"},
      {AllBones(10), "session.source_a.skeleton.bone_lengths_m: a stature of 85.4 m implied"},
  };
}

TEST(SkeletonPlausibility, DegenerateSkeletonsAreInvalidArgumentAtOnce) {
  for (const auto& [d, fragment] : Degenerate()) {
    const auto start = std::chrono::steady_clock::now();
    ExpectRejected(d, fragment);
    // Loosely: decoding takes microseconds; building the body took seconds.
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(50));
  }
}

TEST(SkeletonPlausibility, DegenerateSkeletonsNeverReachTheEngine) {
  testing::TestServer server;
  auto stub = server.Stub();
  for (const auto& [d, fragment] : Degenerate()) {
    v1::RetargetRequest session;
    *session.mutable_session() = WithSourceA(d);
    auto ctx = testing::Context();
    auto stream = stub->Retarget(ctx.get());
    stream->Write(session);
    stream->Write(testing::FrameRequest(0));
    stream->WritesDone();
    v1::RetargetResponse response;
    while (stream->Read(&response)) {
    }
    const grpc::Status s = stream->Finish();
    EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_NE(s.error_message().find(fragment), std::string::npos) << s.error_message();
  }
  EXPECT_EQ(server.counters().opened, 0);  // no engine opened, so no body built
}

TEST(SkeletonPlausibility, HumansFromChildToTallAdultAreAccepted) {
  struct Human {
    double height_m, leg_length, arm_length;
  };
  // A child of 1.1 m (short legs), an average adult, a tall one with long limbs.
  for (const Human& h : {Human{1.1, 0.8, 0.9}, Human{1.78, 1, 1}, Human{2.0, 1.2, 1.2}}) {
    for (v1::JointLayout layout : kLayouts) {
      const absl::Status st =
          Decode(WithSourceA(HumanSkeleton(layout, h.height_m, h.leg_length, h.arm_length)));
      EXPECT_TRUE(st.ok()) << h.height_m << " m, layout " << layout << ": " << st;
    }
  }
}

TEST(SkeletonPlausibility, StatureOutsideTheHumanRange) {
  ExpectRejected(HumanSkeleton(v1::JOINT_LAYOUT_UNSPECIFIED, 3.0),
                 "skeleton.bone_lengths_m: a stature of 3.01 m implied");
  ExpectRejected(HumanSkeleton(v1::KINECT_V2_25, 0.4),
                 "skeleton.rest_joint_positions: a stature of 0.402 m implied");
}

TEST(SkeletonPlausibility, OneArmTwiceTheOtherIsRejected) {
  v1::SourceSkeletonDescription d = HumanSkeleton(v1::JOINT_LAYOUT_UNSPECIFIED, 1.7);
  for (int j : {kLeftElbow, kLeftWrist}) d.set_bone_lengths_m(j, 2 * d.bone_lengths_m(j));
  ExpectRejected(d, "skeleton.bone_lengths_m[18] (left_elbow): the left upper arm (0.");
  ExpectRejected(d, "is 2.00 times the right upper arm");

  // The same from Kinect positions: the right elbow and wrist twice as far out.
  d = HumanSkeleton(v1::KINECT_V2_25, 1.7);
  const v1::Vec3 shoulder = d.rest_joint_positions(8);  // ShoulderRight
  for (int i : {9, 10}) {                               // ElbowRight, WristRight
    v1::Vec3* p = d.mutable_rest_joint_positions(i);
    p->set_x(shoulder.x() + 2 * (p->x() - shoulder.x()));
    p->set_y(shoulder.y() + 2 * (p->y() - shoulder.y()));
    p->set_z(shoulder.z() + 2 * (p->z() - shoulder.z()));
  }
  ExpectRejected(d, "skeleton.rest_joint_positions[9] (ElbowRight): the right upper arm (");
}

TEST(SkeletonPlausibility, LimbOutOfProportionToTheBody) {
  // Both upper arms 3x: symmetric, a human stature, but no human's arms.
  v1::SourceSkeletonDescription d = HumanSkeleton(v1::JOINT_LAYOUT_UNSPECIFIED, 1.2);
  for (int j : {kLeftElbow, kRightElbow}) d.set_bone_lengths_m(j, 3 * d.bone_lengths_m(j));
  ExpectRejected(d, "skeleton.bone_lengths_m[18] (left_elbow): the left upper arm is 0.");
  ExpectRejected(d, "0.555 of the 1.21 m stature the skeleton implies; a human's is 0.074..0.465");
}

}  // namespace
}  // namespace aura::server
