// An in-process aura server on a free loopback port (127.0.0.1:0) with the echo test double,
// plus request builders shared by the server tests.
#pragma once

#include <chrono>
#include <memory>
#include <string>

#include <grpcpp/grpcpp.h>
#include <spdlog/spdlog.h>
#include <sstream>

#include "aura/v1/retarget_service.grpc.pb.h"
#include "server/server_lifecycle.h"
#include "tests/server/echo_engine_for_tests.h"

namespace aura::server::testing {

// Two fake characters, "alice" and "bob": a named body with a simple rest skeleton and no
// meshes (the echo engine needs nothing else).
std::shared_ptr<const CharacterRegistry> FakeRegistry();

// Options every test starts from: loopback port 0, 2 threads, no stats line, short grace.
ServerOptions TestOptions();

class TestServer {
 public:
  explicit TestServer(ServerOptions options = TestOptions(),
                      std::chrono::milliseconds delay = std::chrono::milliseconds(0),
                      EngineFactory factory = nullptr);
  AuraServer& server() { return *server_; }
  int port() const { return server_->port(); }
  std::shared_ptr<grpc::Channel> Channel() const { return channel_; }
  std::unique_ptr<aura::v1::Retargeter::Stub> Stub() const;
  EchoCounters& counters() { return *counters_; }

 private:
  std::shared_ptr<EchoCounters> counters_ = std::make_shared<EchoCounters>();
  std::unique_ptr<AuraServer> server_;
  std::shared_ptr<grpc::Channel> channel_;
};

aura::v1::RetargetRequest SessionRequest(const std::string& target_a = "alice",
                                         const std::string& target_b = "bob",
                                         aura::v1::OverloadPolicy policy = aura::v1::LATEST_ONLY,
                                         uint32_t queue_capacity = 0);
// A valid frame: both people at rest (identity rotations), roots 1 m apart.
aura::v1::RetargetRequest FrameRequest(uint64_t frame_number);
aura::v1::SourceFrame ValidFrame(uint64_t frame_number);

// A human's skeleton description: the built-in bodies' proportions (core/body/proportions.h,
// legs scaled by `leg_length`, arms by `arm_length`) scaled to `height_m`, as bone_lengths_m
// when `layout` is JOINT_LAYOUT_UNSPECIFIED, else as that layout's rest_joint_positions (a
// capture layout's face points at the head).
aura::v1::SourceSkeletonDescription HumanSkeleton(aura::v1::JointLayout layout, double height_m,
                                                  double leg_length = 1, double arm_length = 1);

// A client context with a deadline (tests never hang) and an optional bearer token.
std::unique_ptr<grpc::ClientContext> Context(
    std::chrono::milliseconds deadline = std::chrono::seconds(20),
    const std::string& token = "");

// A stream of the session and frame 0 with `token`, half-closed: its status, and how many
// answers came in `responses`.
grpc::Status OneFrameStream(aura::v1::Retargeter::Stub& stub, const std::string& token,
                            int* responses);

// Server reflection v1alpha, ServerReflectionRequest{list_services: ""} (field 7), called
// generically (Debian ships no reflection stubs): the status, and the answer's bytes in
// `answer` (empty unless OK).
grpc::Status ListServicesByReflection(const std::shared_ptr<grpc::Channel>& channel,
                                      const std::string& token, std::string* answer);

// grpc.health.v1.Health/Check for the whole server, without a token; OK when it answers
// SERVING.
grpc::Status HealthCheck(const std::shared_ptr<grpc::Channel>& channel);

// Sends the default logger's lines to a string for as long as it lives. Read text() only
// once the server that logs is gone (or quiet): the sink's lock does not cover the string.
class LogCapture {
 public:
  LogCapture();
  ~LogCapture();
  std::string text() const { return out_.str(); }

 private:
  std::ostringstream out_;
  std::shared_ptr<spdlog::logger> previous_;
};

// A token file in the temporary directory holding `contents`; the caller removes it.
std::string WriteTokenFile(const std::string& contents);

}  // namespace aura::server::testing
