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

// grpc.health.v1 is not shipped as a generated stub by Debian: call it generically.
// HealthCheckRequest{service=""} is the empty message; the reply is field 1 (status), with
// SERVING = 1, i.e. the bytes 08 01.
TEST(ServerProtocol, HealthServiceAnswersServing) {
  TestServer server;
  grpc::GenericStub generic(server.Channel());
  grpc::ByteBuffer request, response;
  grpc::Slice empty("");
  request = grpc::ByteBuffer(&empty, 1);
  auto ctx = Context();
  std::promise<grpc::Status> done;
  generic.UnaryCall(ctx.get(), "/grpc.health.v1.Health/Check", grpc::StubOptions(), &request,
                    &response, [&](grpc::Status s) { done.set_value(s); });
  grpc::Status s = done.get_future().get();
  ASSERT_TRUE(s.ok()) << s.error_message();
  std::vector<grpc::Slice> slices;
  ASSERT_TRUE(response.Dump(&slices).ok());
  std::string bytes;
  for (const auto& sl : slices) bytes.append(reinterpret_cast<const char*>(sl.begin()), sl.size());
  EXPECT_EQ(bytes, std::string("\x08\x01", 2));
}

// Server reflection v1alpha, ServerReflectionRequest{list_services: ""} (field 7): the
// answer lists our service by name.
TEST(ServerProtocol, ReflectionListsTheService) {
  TestServer server;
  grpc::GenericStub generic(server.Channel());
  grpc::CompletionQueue cq;
  auto ctx = Context();
  auto call = generic.PrepareCall(
      ctx.get(), "/grpc.reflection.v1alpha.ServerReflection/ServerReflectionInfo", &cq);
  void* tag;
  bool ok;
  call->StartCall(reinterpret_cast<void*>(1));
  ASSERT_TRUE(cq.Next(&tag, &ok) && ok);
  grpc::Slice list("\x3a\x00", 2);
  grpc::ByteBuffer request(&list, 1);
  call->Write(request, reinterpret_cast<void*>(2));
  ASSERT_TRUE(cq.Next(&tag, &ok) && ok);
  grpc::ByteBuffer response;
  call->Read(&response, reinterpret_cast<void*>(3));
  ASSERT_TRUE(cq.Next(&tag, &ok) && ok);
  std::vector<grpc::Slice> slices;
  ASSERT_TRUE(response.Dump(&slices).ok());
  std::string bytes;
  for (const auto& sl : slices) bytes.append(reinterpret_cast<const char*>(sl.begin()), sl.size());
  EXPECT_NE(bytes.find("aura.v1.Retargeter"), std::string::npos);
  call->WritesDone(reinterpret_cast<void*>(4));
  ASSERT_TRUE(cq.Next(&tag, &ok));
  grpc::Status status;
  call->Finish(&status, reinterpret_cast<void*>(5));
  ASSERT_TRUE(cq.Next(&tag, &ok));
  EXPECT_TRUE(status.ok()) << status.error_message();
  cq.Shutdown();
  while (cq.Next(&tag, &ok)) {
  }
}

}  // namespace
}  // namespace aura::server::testing
