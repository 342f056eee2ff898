// The Retarget protocol against an in-process server with the echo test double: session
// then frames, ordering errors, unknown characters, bad frames, the unary RPCs, and the
// standard health and reflection services.
#include <gtest/gtest.h>
#include <grpcpp/generic/generic_stub.h>

#include <future>

#include "tests/server/test_server.h"

namespace aura::server::testing {
namespace {

using Stream = grpc::ClientReaderWriter<v1::RetargetRequest, v1::RetargetResponse>;

// Sends `requests`, half-closes, reads every response; returns the final status.
grpc::Status RunStream(v1::Retargeter::Stub& stub, const std::vector<v1::RetargetRequest>& requests,
                       std::vector<v1::RetargetResponse>* responses) {
  auto ctx = Context();
  std::unique_ptr<Stream> stream = stub.Retarget(ctx.get());
  for (const auto& r : requests) {
    if (!stream->Write(r)) break;
  }
  stream->WritesDone();
  v1::RetargetResponse response;
  while (stream->Read(&response)) responses->push_back(response);
  return stream->Finish();
}

TEST(ServerProtocol, SessionThenFramesAreAnsweredInOrder) {
  TestServer server;
  auto stub = server.Stub();
  std::vector<v1::RetargetRequest> requests = {SessionRequest("alice", "bob", v1::QUEUE)};
  for (uint64_t n = 10; n < 15; ++n) requests.push_back(FrameRequest(n));
  std::vector<v1::RetargetResponse> responses;
  grpc::Status s = RunStream(*stub, requests, &responses);
  ASSERT_TRUE(s.ok()) << s.error_message();
  ASSERT_EQ(responses.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(responses[i].frame_number(), 10u + i);
    EXPECT_EQ(responses[i].capture_time_us(), (10 + i) * 16667);
    EXPECT_EQ(responses[i].target_a().rotations_size(), 52);
    EXPECT_EQ(responses[i].target_b().root_position().x(), 0.5);
    EXPECT_EQ(responses[i].diagnostics().frames_dropped(), 0u);
  }
  EXPECT_EQ(server.counters().opened, 1);
}

TEST(ServerProtocol, FrameBeforeSessionIsFailedPrecondition) {
  TestServer server;
  std::vector<v1::RetargetResponse> responses;
  grpc::Status s = RunStream(*server.Stub(), {FrameRequest(0), SessionRequest()}, &responses);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  EXPECT_NE(s.error_message().find("frame 0 arrived before the session"), std::string::npos);
  EXPECT_TRUE(responses.empty());
}

TEST(ServerProtocol, SecondSessionIsFailedPrecondition) {
  TestServer server;
  std::vector<v1::RetargetResponse> responses;
  grpc::Status s =
      RunStream(*server.Stub(), {SessionRequest(), FrameRequest(0), SessionRequest()}, &responses);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::FAILED_PRECONDITION) << s.error_message();
  EXPECT_NE(s.error_message().find("second session"), std::string::npos);
  EXPECT_LE(responses.size(), 1u);  // frame 0 may be answered before the error ends the stream
}

TEST(ServerProtocol, UnknownCharacterIsNotFound) {
  TestServer server;
  std::vector<v1::RetargetResponse> responses;
  grpc::Status s =
      RunStream(*server.Stub(), {SessionRequest("alice", "zed"), FrameRequest(0)}, &responses);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_NE(s.error_message().find("session.target_b: no character named \"zed\""),
            std::string::npos);
  EXPECT_EQ(server.counters().opened, 0);
}

TEST(ServerProtocol, BadFrameEndsTheStreamNamingTheField) {
  TestServer server;
  v1::RetargetRequest bad = FrameRequest(12);
  bad.mutable_frame()->mutable_source_a()->mutable_rotations(7)->set_w(1.8);
  std::vector<v1::RetargetResponse> responses;
  grpc::Status s = RunStream(*server.Stub(),
                             {SessionRequest("alice", "bob", v1::QUEUE), FrameRequest(11), bad,
                              FrameRequest(13)},
                             &responses);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(s.error_message(),
            "frame 12: source_a.rotations[7]: quaternion norm 1.8 is not within 0.001 of 1");
  for (const auto& r : responses) EXPECT_EQ(r.frame_number(), 11u);
}

// Sends each of `messages` as raw bytes on a Retarget call, half-closes, and counts the
// answers; returns the final status.
grpc::Status RunRawStream(const std::shared_ptr<grpc::Channel>& channel,
                          const std::vector<std::string>& messages, int* responses) {
  grpc::GenericStub generic(channel);
  grpc::CompletionQueue cq;
  auto ctx = Context();
  auto call = generic.PrepareCall(ctx.get(), "/aura.v1.Retargeter/Retarget", &cq);
  void* tag;
  bool ok;
  call->StartCall(nullptr);
  cq.Next(&tag, &ok);
  for (const std::string& m : messages) {
    grpc::Slice slice(m.data(), m.size());
    grpc::ByteBuffer buffer(&slice, 1);
    call->Write(buffer, nullptr);
    if (!cq.Next(&tag, &ok) || !ok) break;
  }
  call->WritesDone(nullptr);
  cq.Next(&tag, &ok);
  *responses = 0;
  for (;;) {
    grpc::ByteBuffer response;
    call->Read(&response, nullptr);
    if (!cq.Next(&tag, &ok) || !ok) break;
    ++*responses;
  }
  grpc::Status status;
  call->Finish(&status, nullptr);
  cq.Next(&tag, &ok);
  cq.Shutdown();
  while (cq.Next(&tag, &ok)) {
  }
  return status;
}

// A length-delimited field 1 (`session`) that claims more bytes than follow.
const std::string kGarbage("\x0a\xff\xff\x03\x01", 5);

TEST(ServerProtocol, UnparseableRequestIsInvalidArgumentNamingIt) {
  TestServer server;
  int responses = -1;
  grpc::Status s = RunRawStream(server.Channel(), {kGarbage}, &responses);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << s.error_message();
  EXPECT_EQ(s.error_message(), "request 0: not a parseable aura.v1.RetargetRequest");
  EXPECT_EQ(responses, 0);
}

TEST(ServerProtocol, UnparseableRequestEndsTheStreamAfterTheFramesBeforeIt) {
  TestServer server(TestOptions(), std::chrono::milliseconds(20));
  std::vector<std::string> messages = {
      SessionRequest("alice", "bob", v1::QUEUE).SerializeAsString(),
      FrameRequest(0).SerializeAsString(),
      FrameRequest(1).SerializeAsString(),
      kGarbage,
      FrameRequest(2).SerializeAsString(),
      FrameRequest(3).SerializeAsString()};
  int responses = -1;
  grpc::Status s = RunRawStream(server.Channel(), messages, &responses);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << s.error_message();
  EXPECT_EQ(s.error_message(), "request 3: not a parseable aura.v1.RetargetRequest");
  EXPECT_EQ(responses, 2);  // frames 0 and 1, accepted before it; none after it
}

TEST(ServerProtocol, LongUnknownCharacterNameIsNotEchoedWhole) {
  TestServer server;
  v1::GetCharacterRequest get;
  get.set_name(std::string(100000, 'x'));
  v1::Character c;
  grpc::Status s = server.Stub()->GetCharacter(Context().get(), get, &c);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_NE(s.error_message().find("\"" + std::string(64, 'x') + "...\""), std::string::npos)
      << s.error_message();
  EXPECT_LT(s.error_message().size(), 200u) << s.error_message();
}

TEST(ServerProtocol, ListAndGetCharacters) {
  TestServer server;
  auto stub = server.Stub();
  v1::ListCharactersResponse list;
  ASSERT_TRUE(stub->ListCharacters(Context().get(), {}, &list).ok());
  ASSERT_EQ(list.characters_size(), 2);
  EXPECT_EQ(list.characters(0).name(), "alice");
  EXPECT_EQ(list.characters(1).name(), "bob");

  v1::GetCharacterRequest get;
  get.set_name("bob");
  get.set_include_skin(true);
  v1::Character bob;
  ASSERT_TRUE(stub->GetCharacter(Context().get(), get, &bob).ok());
  EXPECT_EQ(bob.skeleton().joint_names_size(), 52);
  EXPECT_EQ(bob.skeleton().joint_names(0), "pelvis");
  EXPECT_EQ(bob.bone_lengths_m_size(), 52);
  EXPECT_NEAR(bob.bone_lengths_m(3), 0.06, 1e-12);  // spine1 (0.06 m) above pelvis (0)
  EXPECT_EQ(bob.rest_pose().rotations_size(), 52);

  get.set_name("nobody");
  grpc::Status s = stub->GetCharacter(Context().get(), get, &bob);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::NOT_FOUND);
}

TEST(ServerProtocol, GetStatsCountsStreamsAndFrames) {
  TestServer server;
  auto stub = server.Stub();
  std::vector<v1::RetargetRequest> requests = {SessionRequest("alice", "bob", v1::QUEUE)};
  for (uint64_t n = 0; n < 8; ++n) requests.push_back(FrameRequest(n));
  std::vector<v1::RetargetResponse> responses;
  ASSERT_TRUE(RunStream(*stub, requests, &responses).ok());
  v1::ServerStats stats;
  ASSERT_TRUE(stub->GetStats(Context().get(), {}, &stats).ok());
  EXPECT_EQ(stats.streams_total(), 1u);
  EXPECT_EQ(stats.frames_received(), 8u);
  EXPECT_EQ(stats.frames_processed(), 8u);
  EXPECT_EQ(stats.characters(), 2u);
  EXPECT_GT(stats.solve_p99_us(), 0);
}

// grpc.health.v1 is not shipped as a generated stub by Debian: test_server.h calls it
// generically.
TEST(ServerProtocol, HealthServiceAnswersServing) {
  TestServer server;
  grpc::Status s = HealthCheck(server.Channel());
  EXPECT_TRUE(s.ok()) << s.error_message();
}

// Server reflection without a token configured: the answer lists our service by name.
TEST(ServerProtocol, ReflectionListsTheService) {
  TestServer server;
  std::string answer;
  grpc::Status status = ListServicesByReflection(server.Channel(), "", &answer);
  EXPECT_TRUE(status.ok()) << status.error_message();
  EXPECT_NE(answer.find("aura.v1.Retargeter"), std::string::npos);
}

}  // namespace
}  // namespace aura::server::testing
