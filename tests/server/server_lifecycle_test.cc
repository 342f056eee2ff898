// Streams that end badly must not hurt the others, and shutdown with open streams is
// graceful (the current frame is answered) and bounded.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <sys/socket.h>
#include <unistd.h>

#include <thread>

#include "tests/server/test_server.h"

namespace aura::server::testing {
namespace {

using namespace std::chrono_literals;

// Streams `frames` frames through a fresh stream, checking every answer.
void ExpectHealthyStream(v1::Retargeter::Stub& stub, int frames) {
  auto ctx = Context();
  auto stream = stub.Retarget(ctx.get());
  ASSERT_TRUE(stream->Write(SessionRequest("bob", "alice", v1::QUEUE)));
  for (int n = 0; n < frames; ++n) ASSERT_TRUE(stream->Write(FrameRequest(n)));
  stream->WritesDone();
  int answered = 0;
  v1::RetargetResponse r;
  while (stream->Read(&r)) ++answered;
  EXPECT_TRUE(stream->Finish().ok());
  EXPECT_EQ(answered, frames);
}

TEST(ServerLifecycle, ClientVanishingMidStreamLeavesOthersHealthy) {
  TestServer server(TestOptions(), 5ms);
  auto stub = server.Stub();
  for (int round = 0; round < 3; ++round) {
    auto ctx = Context();
    auto stream = stub->Retarget(ctx.get());
    ASSERT_TRUE(stream->Write(SessionRequest()));
    for (int n = 0; n < 20; ++n) stream->Write(FrameRequest(n));
    v1::RetargetResponse r;
    ASSERT_TRUE(stream->Read(&r));
    ctx->TryCancel();  // the client process "dies" with frames in flight
    while (stream->Read(&r)) {
    }
    EXPECT_EQ(stream->Finish().error_code(), grpc::StatusCode::CANCELLED);
  }
  ExpectHealthyStream(*stub, 10);
  for (int i = 0; i < 50 && server.server().open_streams() > 0; ++i) std::this_thread::sleep_for(20ms);
  EXPECT_EQ(server.server().open_streams(), 0);
}

TEST(ServerLifecycle, ShutdownWithOpenStreamsIsGracefulAndBounded) {
  ServerOptions options = TestOptions();
  options.shutdown_grace_s = 1;
  TestServer server(options, 100ms);
  auto stub = server.Stub();
  constexpr int kStreams = 3;
  std::vector<std::unique_ptr<grpc::ClientContext>> contexts;
  std::vector<std::unique_ptr<grpc::ClientReaderWriter<v1::RetargetRequest, v1::RetargetResponse>>>
      streams;
  for (int i = 0; i < kStreams; ++i) {
    contexts.push_back(Context());
    streams.push_back(stub->Retarget(contexts.back().get()));
    ASSERT_TRUE(streams.back()->Write(SessionRequest()));
    ASSERT_TRUE(streams.back()->Write(FrameRequest(0)));
    v1::RetargetResponse r;
    ASSERT_TRUE(streams.back()->Read(&r));
    ASSERT_TRUE(streams.back()->Write(FrameRequest(1)));  // in flight during shutdown
  }
  std::this_thread::sleep_for(20ms);
  const auto start = std::chrono::steady_clock::now();
  server.server().Shutdown();
  const auto took = std::chrono::steady_clock::now() - start;
  EXPECT_LT(took, 2s);
  for (auto& stream : streams) {
    v1::RetargetResponse r;
    int answered = 0;
    while (stream->Read(&r)) ++answered;
    EXPECT_LE(answered, 1);  // frame 1, if it was being solved when shutdown began
    grpc::Status s = stream->Finish();
    EXPECT_EQ(s.error_code(), grpc::StatusCode::UNAVAILABLE) << s.error_message();
  }
  EXPECT_EQ(server.server().open_streams(), 0);
}

TEST(ServerLifecycle, ShutdownCancelsStreamsThatOutliveTheGrace) {
  ServerOptions options = TestOptions();
  options.shutdown_grace_s = 0.2;
  TestServer server(options, 5000ms);  // a frame that takes far longer than the grace
  auto stub = server.Stub();
  auto ctx = Context();
  auto stream = stub->Retarget(ctx.get());
  ASSERT_TRUE(stream->Write(SessionRequest()));
  ASSERT_TRUE(stream->Write(FrameRequest(0)));
  std::this_thread::sleep_for(100ms);
  const auto start = std::chrono::steady_clock::now();
  server.server().Shutdown();
  EXPECT_LT(std::chrono::steady_clock::now() - start, 2s);
  v1::RetargetResponse r;
  while (stream->Read(&r)) {
  }
  EXPECT_FALSE(stream->Finish().ok());
  EXPECT_EQ(server.counters().cancelled, 1);
}

// A client connection that stays open and idle (an HTTP/2 peer that sent its preface and
// then nothing, and does not close on GOAWAY) holds no stream: shutdown has nothing to wait for.
TEST(ServerLifecycle, ShutdownWithAnIdleConnectionIsImmediate) {
  ServerOptions options = TestOptions();
  options.shutdown_grace_s = 3;
  TestServer server(options);
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<uint16_t>(server.port()));
  ::inet_pton(AF_INET, "127.0.0.1", &address.sin_addr);
  ASSERT_EQ(::connect(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address), 0);
  // The client preface and an empty SETTINGS frame.
  const std::string hello =
      std::string("PRI * HTTP/2.0\r\n\r\nSM\r\n\r\n") + std::string("\0\0\0\x04\0\0\0\0\0", 9);
  ASSERT_EQ(::write(fd, hello.data(), hello.size()), static_cast<ssize_t>(hello.size()));
  std::this_thread::sleep_for(100ms);
  const auto start = std::chrono::steady_clock::now();
  server.server().Shutdown();
  EXPECT_LT(std::chrono::steady_clock::now() - start, 500ms);
  ::close(fd);
}

}  // namespace
}  // namespace aura::server::testing
