// The session message is validated once, when the stream opens; errors name the field.
#include "server/session_validation.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/retarget/batch_retarget.h"
#include "tests/server/test_server.h"

namespace aura::server {
namespace {

using testing::SessionRequest;

absl::Status Decode(const v1::SessionOpen& s, SessionConfig* config = nullptr,
                    StreamPolicy* policy = nullptr) {
  static const auto registry = testing::FakeRegistry();
  SessionConfig c;
  StreamPolicy p;
  return DecodeSession(s, *registry, config ? config : &c, policy ? policy : &p);
}

void Expect(const v1::SessionOpen& s, absl::StatusCode code, const std::string& fragment) {
  absl::Status st = Decode(s);
  EXPECT_EQ(st.code(), code) << st;
  EXPECT_NE(std::string(st.message()).find(fragment), std::string::npos) << st.message();
}

TEST(SessionValidation, AcceptsAndAppliesDefaults) {
  SessionConfig c;
  StreamPolicy p;
  ASSERT_TRUE(Decode(SessionRequest().session(), &c, &p).ok());
  EXPECT_EQ(c.targets[0]->body.name, "alice");
  EXPECT_EQ(c.targets[1]->body.name, "bob");
  EXPECT_EQ(c.sources[0].character->body.name, "alice");
  EXPECT_EQ(c.options.weights.interaction, 3.0);
  EXPECT_EQ(c.options.weights.direction, 1.0);
  EXPECT_EQ(c.options.weights.root, 0.3);
  EXPECT_EQ(c.options.weights.contact, 0.5);
  EXPECT_EQ(c.options.weights.joint_angle, 0.1);
  EXPECT_EQ(c.options.weights.smoothness, 0.0);
  EXPECT_EQ(p.overload, StreamPolicy::Overload::kLatestOnly);
  EXPECT_EQ(p.queue_capacity, 1);
  EXPECT_DOUBLE_EQ(c.options.frame_time_s, 1.0 / 30);
  // A stream starts from the batch program's defaults, so the same input and options give the
  // same output either way.
  const SessionOptions batch = BatchRequest{}.session;
  EXPECT_EQ(c.options.guard_rounds, batch.guard_rounds);
  EXPECT_EQ(c.options.guard_rounds, 0);
  EXPECT_EQ(c.options.max_iterations, batch.max_iterations);
  EXPECT_EQ(c.options.function_tolerance, batch.function_tolerance);
  EXPECT_EQ(c.options.query_spacing, batch.query_spacing);
  EXPECT_EQ(c.options.interaction_falloff, batch.interaction_falloff);
  EXPECT_EQ(c.options.max_ik_constraints, batch.max_ik_constraints);
}

TEST(SessionValidation, QueuePolicyCapacity) {
  StreamPolicy p;
  ASSERT_TRUE(Decode(SessionRequest("alice", "bob", v1::QUEUE).session(), nullptr, &p).ok());
  EXPECT_EQ(p.queue_capacity, kDefaultQueueCapacity);
  Expect(SessionRequest("alice", "bob", v1::QUEUE, 5000).session(),
         absl::StatusCode::kInvalidArgument, "session.queue_capacity: 5000 is beyond");
  Expect(SessionRequest("alice", "bob", v1::LATEST_ONLY, 8).session(),
         absl::StatusCode::kInvalidArgument, "queue_capacity: applies to the QUEUE policy");
  v1::SessionOpen s = SessionRequest().session();
  s.set_overload_policy(static_cast<v1::OverloadPolicy>(7));
  Expect(s, absl::StatusCode::kInvalidArgument, "session.overload_policy: unknown value 7");
}

TEST(SessionValidation, UnknownCharactersAreNotFound) {
  Expect(SessionRequest("carol", "bob").session(), absl::StatusCode::kNotFound,
         "session.target_a: no character named \"carol\"");
  v1::SessionOpen s = SessionRequest().session();
  s.mutable_source_b()->set_character("dave");
  Expect(s, absl::StatusCode::kNotFound, "session.source_b.character: no character named");
}

TEST(SessionValidation, MissingNamesAndSources) {
  Expect(SessionRequest("alice", "").session(), absl::StatusCode::kInvalidArgument,
         "session.target_b: no character name given");
  v1::SessionOpen s = SessionRequest().session();
  s.clear_source_a();
  Expect(s, absl::StatusCode::kInvalidArgument, "session.source_a: set `character` or");
  Expect(SessionRequest(std::string(1000, 'x'), "bob").session(),
         absl::StatusCode::kInvalidArgument, "name of 1000 bytes");
}

TEST(SessionValidation, WeightsMustBeFiniteAndNonNegative) {
  v1::SessionOpen s = SessionRequest().session();
  s.mutable_weights()->set_direction(-1);
  Expect(s, absl::StatusCode::kInvalidArgument, "session.weights.direction: -1 is not a weight");
  s = SessionRequest().session();
  s.mutable_weights()->set_smoothing(std::nan(""));
  Expect(s, absl::StatusCode::kInvalidArgument, "session.weights.smoothness: nan");
  s = SessionRequest().session();
  s.mutable_weights()->set_interaction(0);  // explicit zero is a choice, not "unset"
  SessionConfig c;
  ASSERT_TRUE(Decode(s, &c).ok());
  EXPECT_EQ(c.options.weights.interaction, 0);
}

TEST(SessionValidation, SkeletonDescriptions) {
  v1::SessionOpen s = SessionRequest().session();
  v1::SourceSkeletonDescription* d = s.mutable_source_a()->mutable_skeleton();
  Expect(s, absl::StatusCode::kInvalidArgument,
         "session.source_a.skeleton: set exactly one of rest_joint_positions and bone_lengths_m");
  d->add_bone_lengths_m(0);  // the root's
  for (int j = 1; j < 51; ++j) d->add_bone_lengths_m(0.1);
  Expect(s, absl::StatusCode::kInvalidArgument, "skeleton.bone_lengths_m: has 51 values");
  d->add_bone_lengths_m(-0.1);
  Expect(s, absl::StatusCode::kInvalidArgument, "skeleton.bone_lengths_m[51]: -0.1 m");
  d->set_bone_lengths_m(51, 0.1);
  SessionConfig c;
  ASSERT_TRUE(Decode(s, &c).ok());
  ASSERT_TRUE(c.sources[0].skeleton && c.sources[0].skeleton->bone_lengths);

  d->clear_bone_lengths_m();
  *d->mutable_rest_joint_positions() =
      testing::HumanSkeleton(v1::AZURE_KINECT_32, 1.7).rest_joint_positions();
  Expect(s, absl::StatusCode::kInvalidArgument, "skeleton.layout: rest_joint_positions need");
  d->set_layout(v1::AZURE_KINECT_32);
  ASSERT_TRUE(Decode(s, &c).ok());
  EXPECT_EQ(c.sources[0].skeleton->rest_positions.size(), 32u);
  d->set_layout(v1::KINECT_V2_25);
  Expect(s, absl::StatusCode::kInvalidArgument, "rest_joint_positions: has 32 positions");
  d->set_layout(v1::AZURE_KINECT_32);
  d->mutable_rest_joint_positions(4)->set_z(std::nan(""));
  Expect(s, absl::StatusCode::kInvalidArgument, "skeleton.rest_joint_positions[4]: nan");
}

// The proto's contract for bone_lengths_m: canonical order (layout CANONICAL_52 or unset),
// and the root, which ends no bone, has length 0.
TEST(SessionValidation, BoneLengthsFollowTheCanonicalContract) {
  v1::SessionOpen s = SessionRequest().session();
  v1::SourceSkeletonDescription* d = s.mutable_source_b()->mutable_skeleton();
  for (int j = 0; j < 52; ++j) d->add_bone_lengths_m(j == 0 ? 0 : 0.1);
  ASSERT_TRUE(Decode(s).ok());
  d->set_layout(v1::CANONICAL_52);
  ASSERT_TRUE(Decode(s).ok());
  d->set_bone_lengths_m(0, 0.5);
  Expect(s, absl::StatusCode::kInvalidArgument,
         "session.source_b.skeleton.bone_lengths_m[0]: 0.5 m given for the root");
  d->set_bone_lengths_m(0, 0);
  d->set_layout(v1::KINECT_V2_25);
  Expect(s, absl::StatusCode::kInvalidArgument,
         "session.source_b.skeleton.layout: bone_lengths_m are in canonical order; the layout "
         "must be CANONICAL_52 or unset, not KINECT_V2_25");
  d->set_layout(static_cast<v1::JointLayout>(99));
  Expect(s, absl::StatusCode::kInvalidArgument, "not unknown value 99");
}

TEST(SessionValidation, LabelLength) {
  v1::SessionOpen s = SessionRequest().session();
  s.set_label(std::string(200, 'l'));
  Expect(s, absl::StatusCode::kInvalidArgument, "session.label: 200 bytes");
}

TEST(SessionValidation, FrameRate) {
  v1::SessionOpen s = SessionRequest().session();
  s.set_frame_rate_hz(120);
  SessionConfig c;
  ASSERT_TRUE(Decode(s, &c).ok());
  EXPECT_DOUBLE_EQ(c.options.frame_time_s, 1.0 / 120);
  for (double bad : {0.5, 5000.0, -30.0, std::nan("")}) {
    s.set_frame_rate_hz(bad);
    Expect(s, absl::StatusCode::kInvalidArgument, "session.frame_rate_hz: ");
  }
}

TEST(SessionValidation, PenetrationGuardAndFalloff) {
  v1::SessionOpen s = SessionRequest().session();
  SessionConfig c;
  ASSERT_TRUE(Decode(s, &c).ok());
  EXPECT_EQ(c.options.guard_rounds, 0);
  EXPECT_EQ(c.options.interaction_falloff, InteractionFalloff::kContact);
  s.set_penetration_guard_rounds(2);
  s.set_interaction_falloff(v1::PAPER_FALLOFF);
  ASSERT_TRUE(Decode(s, &c).ok());
  EXPECT_EQ(c.options.guard_rounds, 2);
  EXPECT_EQ(c.options.interaction_falloff, InteractionFalloff::kPaper);
  s.set_penetration_guard_rounds(5);
  Expect(s, absl::StatusCode::kInvalidArgument, "session.penetration_guard_rounds: 5 is outside");
  s.set_penetration_guard_rounds(1);
  s.set_interaction_falloff(static_cast<v1::InteractionFalloff>(7));
  Expect(s, absl::StatusCode::kInvalidArgument, "session.interaction_falloff: unknown value 7");
}

}  // namespace
}  // namespace aura::server
