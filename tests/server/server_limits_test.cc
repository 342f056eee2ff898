// Overload policies end to end, and the server's limits: concurrent streams, message size,
// idle timeout, client deadlines.
#include <gtest/gtest.h>

#include <thread>

#include "tests/server/test_server.h"

namespace aura::server::testing {
namespace {

using namespace std::chrono_literals;
using Stream = grpc::ClientReaderWriter<v1::RetargetRequest, v1::RetargetResponse>;

// Opens a stream and waits for the answer to its first frame, so that it really holds one of
// the server's stream slots.
std::unique_ptr<Stream> OpenAnsweredStream(v1::Retargeter::Stub* stub, grpc::ClientContext* ctx) {
  std::unique_ptr<Stream> stream = stub->Retarget(ctx);
  EXPECT_TRUE(stream->Write(SessionRequest()));
  EXPECT_TRUE(stream->Write(FrameRequest(0)));
  v1::RetargetResponse r;
  EXPECT_TRUE(stream->Read(&r));
  return stream;
}

TEST(ServerLimits, LatestOnlyDropsAndCountsWhenTheClientIsFaster) {
  TestServer server(TestOptions(), 20ms);  // the double takes 20 ms a frame
  auto stub = server.Stub();
  auto ctx = Context();
  auto stream = stub->Retarget(ctx.get());
  ASSERT_TRUE(stream->Write(SessionRequest()));
  constexpr int kFrames = 60;
  for (int n = 0; n < kFrames; ++n) ASSERT_TRUE(stream->Write(FrameRequest(n)));  // at once
  stream->WritesDone();
  std::vector<v1::RetargetResponse> responses;
  v1::RetargetResponse r;
  while (stream->Read(&r)) responses.push_back(r);
  ASSERT_TRUE(stream->Finish().ok());
  ASSERT_FALSE(responses.empty());
  ASSERT_LT(responses.size(), static_cast<size_t>(kFrames));
  for (size_t i = 1; i < responses.size(); ++i) {
    EXPECT_GT(responses[i].frame_number(), responses[i - 1].frame_number());
    EXPECT_GE(responses[i].diagnostics().frames_dropped(),
              responses[i - 1].diagnostics().frames_dropped());
  }
  // Every frame was either answered or dropped, and the newest one is always answered.
  EXPECT_EQ(responses.back().frame_number(), kFrames - 1u);
  EXPECT_EQ(responses.size() + responses.back().diagnostics().frames_dropped(),
            static_cast<size_t>(kFrames));
  EXPECT_EQ(server.server().stats().Snapshot().frames_dropped,
            responses.back().diagnostics().frames_dropped());
}

TEST(ServerLimits, QueueLosesNothing) {
  TestServer server(TestOptions(), 2ms);
  auto stub = server.Stub();
  auto ctx = Context();
  auto stream = stub->Retarget(ctx.get());
  ASSERT_TRUE(stream->Write(SessionRequest("alice", "bob", v1::QUEUE, 4)));
  constexpr int kFrames = 150;
  std::thread writer([&] {
    for (int n = 0; n < kFrames; ++n) {
      if (!stream->Write(FrameRequest(n))) return;
    }
    stream->WritesDone();
  });
  int expected = 0;
  v1::RetargetResponse r;
  while (stream->Read(&r)) {
    EXPECT_EQ(r.frame_number(), static_cast<uint64_t>(expected++));
    EXPECT_EQ(r.diagnostics().frames_dropped(), 0u);
  }
  writer.join();
  ASSERT_TRUE(stream->Finish().ok());
  EXPECT_EQ(expected, kFrames);
}

TEST(ServerLimits, StreamsBeyondTheMaximumAreResourceExhausted) {
  ServerOptions options = TestOptions();
  options.max_streams = 2;
  TestServer server(options);
  auto stub = server.Stub();
  std::vector<std::unique_ptr<grpc::ClientContext>> contexts;
  std::vector<std::unique_ptr<Stream>> open;
  for (int i = 0; i < 2; ++i) {
    contexts.push_back(Context());
    open.push_back(OpenAnsweredStream(stub.get(), contexts.back().get()));
    if (::testing::Test::HasFailure()) return;
  }
  auto ctx = Context();
  auto third = stub->Retarget(ctx.get());
  third->Write(SessionRequest());
  v1::RetargetResponse r;
  EXPECT_FALSE(third->Read(&r));
  grpc::Status s = third->Finish();
  EXPECT_EQ(s.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED) << s.error_message();
  EXPECT_NE(s.error_message().find("limit of 2 concurrent streams"), std::string::npos);
  for (auto& st : open) {
    st->WritesDone();
    EXPECT_TRUE(st->Finish().ok());
  }
  // A slot frees up once a stream ends: the client's Finish can return before the server's
  // reactor has released it, so wait (bounded) for the server to see the streams closed.
  for (int i = 0; i < 200 && server.server().stats().Snapshot().active_streams > 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  auto ctx2 = Context();
  auto again = stub->Retarget(ctx2.get());
  again->Write(SessionRequest());
  again->Write(FrameRequest(1));
  EXPECT_TRUE(again->Read(&r));
  again->WritesDone();
  EXPECT_TRUE(again->Finish().ok());
  EXPECT_EQ(server.server().stats().Snapshot().streams_rejected, 1u);
}

TEST(ServerLimits, RejectedStreamIsLoggedWithReasonCodeAndPeer) {
  LogCapture log;
  {
    ServerOptions options = TestOptions();
    options.max_streams = 1;
    TestServer server(options);
    auto stub = server.Stub();
    auto ctx = Context();
    auto open = OpenAnsweredStream(stub.get(), ctx.get());
    ASSERT_FALSE(::testing::Test::HasFailure());
    v1::RetargetResponse r;
    auto ctx2 = Context();
    auto refused = stub->Retarget(ctx2.get());
    refused->Write(SessionRequest());
    EXPECT_FALSE(refused->Read(&r));
    EXPECT_EQ(refused->Finish().error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
    open->WritesDone();
    EXPECT_TRUE(open->Finish().ok());
  }
  const std::string text = log.text();
  const size_t line = text.find("rejected");
  ASSERT_NE(line, std::string::npos) << text;
  const std::string rejected = text.substr(line, text.find('\n', line) - line);
  EXPECT_NE(rejected.find("RESOURCE_EXHAUSTED"), std::string::npos) << rejected;
  EXPECT_NE(rejected.find("limit of 1 concurrent streams"), std::string::npos) << rejected;
  EXPECT_NE(text.find("stream from ipv4:127.0.0.1:"), std::string::npos) << text;
}

TEST(ServerLimits, OversizedMessageIsRefused) {
  ServerOptions options = TestOptions();
  options.max_message_bytes = 8192;
  TestServer server(options);
  auto stub = server.Stub();
  auto ctx = Context();
  auto stream = stub->Retarget(ctx.get());
  v1::RetargetRequest huge = FrameRequest(0);
  for (int i = 0; i < 5000; ++i) huge.mutable_frame()->mutable_source_a()->add_rotations()->set_w(1);
  stream->Write(SessionRequest());
  stream->Write(huge);
  stream->WritesDone();
  v1::RetargetResponse r;
  while (stream->Read(&r)) {
  }
  EXPECT_EQ(stream->Finish().error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
}

TEST(ServerLimits, IdleStreamEndsWithDeadlineExceeded) {
  ServerOptions options = TestOptions();
  options.idle_timeout_s = 0.3;
  TestServer server(options);
  auto stub = server.Stub();
  auto ctx = Context();
  auto stream = stub->Retarget(ctx.get());
  ASSERT_TRUE(stream->Write(SessionRequest()));
  const auto start = std::chrono::steady_clock::now();
  v1::RetargetResponse r;
  EXPECT_FALSE(stream->Read(&r));  // nothing sent: the server gives up on us
  grpc::Status s = stream->Finish();
  EXPECT_EQ(s.error_code(), grpc::StatusCode::DEADLINE_EXCEEDED) << s.error_message();
  EXPECT_NE(s.error_message().find("stream idle"), std::string::npos);
  EXPECT_LT(std::chrono::steady_clock::now() - start, 3s);
}

TEST(ServerLimits, ClientDeadlineCancelsTheWork) {
  TestServer server(TestOptions(), 50ms);
  auto stub = server.Stub();
  auto ctx = Context(300ms);
  auto stream = stub->Retarget(ctx.get());
  stream->Write(SessionRequest("alice", "bob", v1::QUEUE, 100));
  for (int n = 0; n < 100; ++n) stream->Write(FrameRequest(n));  // 5 s of work
  v1::RetargetResponse r;
  while (stream->Read(&r)) {
  }
  EXPECT_EQ(stream->Finish().error_code(), grpc::StatusCode::DEADLINE_EXCEEDED);
  std::this_thread::sleep_for(200ms);
  const int processed = server.counters().processed;
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(server.counters().processed, processed);  // no more frames solved
  EXPECT_LT(processed, 20);
  EXPECT_EQ(server.server().open_streams(), 0);
}

}  // namespace
}  // namespace aura::server::testing
