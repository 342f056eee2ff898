#include "tests/server/test_server.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <future>

#include <grpcpp/generic/generic_stub.h>
#include <spdlog/sinks/ostream_sink.h>

#include "core/body/proportions.h"
#include "core/motion/capture_layouts.h"

namespace aura::server::testing {

std::shared_ptr<const CharacterRegistry> FakeRegistry() {
  std::vector<CharacterModelPtr> models;
  for (const char* name : {"bob", "alice"}) {
    auto m = std::make_shared<CharacterModel>();
    m->body.name = name;
    m->family = "test";
    for (int j = 0; j < kNumJoints; ++j) {
      m->body.skeleton.rest_positions.row(j) = Eigen::RowVector3d(0, 0.02 * j, 0);
    }
    models.push_back(std::move(m));
  }
  auto registry = CharacterRegistry::FromModels(std::move(models));
  if (!registry.ok()) std::abort();
  return *registry;
}

ServerOptions TestOptions() {
  ServerOptions o;
  o.listen = "127.0.0.1:0";
  o.threads = 2;
  o.stats_interval_s = 0;
  o.shutdown_grace_s = 2;
  o.idle_timeout_s = 0;
  return o;
}

TestServer::TestServer(ServerOptions options, std::chrono::milliseconds delay,
                       EngineFactory factory) {
  if (!factory) factory = EchoEngineFactoryForTests(delay, counters_);
  auto server = AuraServer::Start(options, FakeRegistry(), std::move(factory));
  if (!server.ok()) std::abort();
  server_ = *std::move(server);
  channel_ = grpc::CreateChannel("127.0.0.1:" + std::to_string(server_->port()),
                                 grpc::InsecureChannelCredentials());
}

std::unique_ptr<v1::Retargeter::Stub> TestServer::Stub() const {
  return v1::Retargeter::NewStub(channel_);
}

v1::RetargetRequest SessionRequest(const std::string& target_a, const std::string& target_b,
                                   v1::OverloadPolicy policy, uint32_t queue_capacity) {
  v1::RetargetRequest r;
  v1::SessionOpen* s = r.mutable_session();
  s->mutable_source_a()->set_character("alice");
  s->mutable_source_b()->set_character("bob");
  s->set_target_a(target_a);
  s->set_target_b(target_b);
  s->set_overload_policy(policy);
  s->set_queue_capacity(queue_capacity);
  s->set_label("test");
  return r;
}

v1::SourceFrame ValidFrame(uint64_t frame_number) {
  v1::SourceFrame f;
  f.set_frame_number(frame_number);
  f.set_capture_time_us(static_cast<int64_t>(frame_number) * 16667);
  for (int p = 0; p < 2; ++p) {
    v1::SourcePose* pose = p == 0 ? f.mutable_source_a() : f.mutable_source_b();
    pose->mutable_root_position()->set_x(p == 0 ? -0.5 : 0.5);
    pose->mutable_root_position()->set_y(0.9);
    for (int j = 0; j < kNumJoints; ++j) pose->add_rotations()->set_w(1);
  }
  return f;
}

v1::RetargetRequest FrameRequest(uint64_t frame_number) {
  v1::RetargetRequest r;
  *r.mutable_frame() = ValidFrame(frame_number);
  return r;
}

v1::SourceSkeletonDescription HumanSkeleton(v1::JointLayout layout, double height_m,
                                            double leg_length, double arm_length) {
  constexpr double kShapeHeightM = 1.78;  // within BodyShape's range; then scaled
  BodyShape shape;
  shape.height_m = kShapeHeightM;
  shape.arm_length = arm_length;
  shape.leg_length = leg_length;
  const Skeleton body = SkeletonForShape(shape);
  const Eigen::MatrixXd rest = body.rest_positions * (height_m / kShapeHeightM);
  v1::SourceSkeletonDescription d;
  if (layout == v1::JOINT_LAYOUT_UNSPECIFIED) {
    for (int j = 0; j < kNumJoints; ++j) {
      d.add_bone_lengths_m(j == 0 ? 0 : (rest.row(j) - rest.row(kJointParents[j])).norm());
    }
    return d;
  }
  d.set_layout(layout);
  std::vector<int> canonical(kNumJoints);
  for (int j = 0; j < kNumJoints; ++j) canonical[j] = j;
  if (layout == v1::KINECT_V2_25) canonical = KinectV2Layout().canonical;
  if (layout == v1::AZURE_KINECT_32) canonical = AzureKinectLayout().canonical;
  for (int c : canonical) {
    v1::Vec3* p = d.add_rest_joint_positions();
    const int j = c >= 0 ? c : kHead;
    p->set_x(rest(j, 0));
    p->set_y(rest(j, 1));
    p->set_z(rest(j, 2));
  }
  return d;
}

std::unique_ptr<grpc::ClientContext> Context(std::chrono::milliseconds deadline,
                                             const std::string& token) {
  auto ctx = std::make_unique<grpc::ClientContext>();
  ctx->set_deadline(std::chrono::system_clock::now() + deadline);
  if (!token.empty()) ctx->AddMetadata("authorization", "Bearer " + token);
  return ctx;
}

grpc::Status OneFrameStream(v1::Retargeter::Stub& stub, const std::string& token, int* responses) {
  auto ctx = Context(std::chrono::seconds(10), token);
  auto stream = stub.Retarget(ctx.get());
  stream->Write(SessionRequest());
  stream->Write(FrameRequest(0));
  stream->WritesDone();
  v1::RetargetResponse r;
  *responses = 0;
  while (stream->Read(&r)) ++*responses;
  return stream->Finish();
}

grpc::Status ListServicesByReflection(const std::shared_ptr<grpc::Channel>& channel,
                                      const std::string& token, std::string* answer) {
  answer->clear();
  grpc::GenericStub generic(channel);
  grpc::CompletionQueue cq;
  auto ctx = Context(std::chrono::seconds(10), token);
  auto call = generic.PrepareCall(
      ctx.get(), "/grpc.reflection.v1alpha.ServerReflection/ServerReflectionInfo", &cq);
  void* tag;
  bool ok;
  call->StartCall(reinterpret_cast<void*>(1));
  cq.Next(&tag, &ok);
  grpc::Slice list("\x3a\x00", 2);
  grpc::ByteBuffer request(&list, 1);
  call->Write(request, reinterpret_cast<void*>(2));
  cq.Next(&tag, &ok);
  grpc::ByteBuffer response;
  call->Read(&response, reinterpret_cast<void*>(3));
  cq.Next(&tag, &ok);
  std::string bytes;
  if (ok) {
    std::vector<grpc::Slice> slices;
    if (response.Dump(&slices).ok()) {
      for (const auto& sl : slices) {
        bytes.append(reinterpret_cast<const char*>(sl.begin()), sl.size());
      }
    }
  }
  call->WritesDone(reinterpret_cast<void*>(4));
  cq.Next(&tag, &ok);
  grpc::Status status;
  call->Finish(&status, reinterpret_cast<void*>(5));
  cq.Next(&tag, &ok);
  cq.Shutdown();
  while (cq.Next(&tag, &ok)) {
  }
  if (status.ok()) *answer = std::move(bytes);
  return status;
}

grpc::Status HealthCheck(const std::shared_ptr<grpc::Channel>& channel) {
  grpc::GenericStub generic(channel);
  grpc::Slice empty("");
  grpc::ByteBuffer request(&empty, 1), response;
  auto ctx = Context(std::chrono::seconds(10));
  std::promise<grpc::Status> done;
  generic.UnaryCall(ctx.get(), "/grpc.health.v1.Health/Check", grpc::StubOptions(), &request,
                    &response, [&](grpc::Status s) { done.set_value(s); });
  grpc::Status s = done.get_future().get();
  if (!s.ok()) return s;
  std::vector<grpc::Slice> slices;
  if (!response.Dump(&slices).ok()) return {grpc::StatusCode::INTERNAL, "undumpable answer"};
  std::string bytes;
  for (const auto& sl : slices) bytes.append(reinterpret_cast<const char*>(sl.begin()), sl.size());
  // HealthCheckResponse{status: SERVING}: field 1, value 1.
  if (bytes != std::string("\x08\x01", 2)) return {grpc::StatusCode::UNKNOWN, "not SERVING"};
  return grpc::Status::OK;
}

LogCapture::LogCapture() : previous_(spdlog::default_logger()) {
  auto sink = std::make_shared<spdlog::sinks::ostream_sink_mt>(out_, /*force_flush=*/true);
  spdlog::set_default_logger(std::make_shared<spdlog::logger>("capture", std::move(sink)));
}

LogCapture::~LogCapture() { spdlog::set_default_logger(previous_); }

std::string WriteTokenFile(const std::string& contents) {
  const std::string path =
      (std::filesystem::temp_directory_path() /
       ("aura_token_" + std::to_string(::getpid()) + "_" + std::to_string(std::rand())))
          .string();
  std::ofstream(path) << contents;
  return path;
}

}  // namespace aura::server::testing
