// The server's per-frame path allocates nothing in the steady state, on a capture-rig stream
// (Kinect v2 joint positions) of an authored hug onto the built cast: the stages a frame goes
// through in the Retarget reactor, in its order, with the production engine
// (AuraEngineFactory): parse the request from its wire bytes with the reactor's
// RequestParser, DecodeFrame, PendingFrames Push and Pop, the engine's Process (the joint
// position fit of both actors, then the RetargetSession), PoseToProto into a recycled
// response and its serialisation. Every heap allocation of the process is counted
// (tests/common/heap_counter.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "aura/v1/retarget_service.pb.h"
#include "core/motion/capture_layouts.h"
#include "core/motion/position_clip.h"
#include "server/aura_retarget_engine.h"
#include "server/character_registry.h"
#include "server/frame_validation.h"
#include "server/pending_frames.h"
#include "server/proto_convert.h"
#include "server/request_parser.h"
#include "server/session_validation.h"
#include "tests/common/heap_counter.h"
#include "tests/retarget/cast_fixture.h"
#include "tests/scene/test_scenes.h"

namespace aura::server {
namespace {

using scene::AuthoredScene;
using scene::SceneKind;

constexpr int kWarmUpFrames = 3;  // as tests/retarget/frame_allocation_test.cc

CharacterModelPtr Model(const std::string& name) {
  absl::StatusOr<CharacterModelPtr> m = testing_retarget::Cast().Find(name);
  EXPECT_TRUE(m.ok()) << m.status();
  return m.ok() ? *m : nullptr;
}

// The suite's hug (tests/scene/test_scenes.h) as a Kinect v2 rig would record it, one serialised
// RetargetRequest per frame.
std::vector<std::string> HugRequests() {
  const std::array<RuntimeCharacter, 2>& actors = testing_scene::Actors();
  const AuthoredScene* scene = &testing_scene::TestScene(SceneKind::kHug);
  if (scene->poses[0].empty() || !actors[0].model) return {};
  std::array<PositionClip, 2> clips;
  for (int i = 0; i < 2; ++i) {
    clips[i] = PositionClipFromPoses(KinectV2Layout(), actors[i].model->body.skeleton,
                                     scene->poses[i], scene->frame_time_s);
  }
  std::vector<std::string> requests;
  for (size_t f = 0; f < clips[0].frames.size(); ++f) {
    v1::RetargetRequest request;
    v1::SourceFrame* frame = request.mutable_frame();
    frame->set_frame_number(f);
    frame->set_capture_time_us(static_cast<int64_t>(f * 33333));
    for (int i = 0; i < 2; ++i) {
      v1::SourcePose* pose = i == 0 ? frame->mutable_source_a() : frame->mutable_source_b();
      pose->set_layout(v1::KINECT_V2_25);
      const JointPositionFrame& x = clips[i].frames[f];
      for (Eigen::Index k = 0; k < x.rows(); ++k) {
        v1::Vec3* p = pose->add_joint_positions();
        p->set_x(x(k, 0));
        p->set_y(x(k, 1));
        p->set_z(x(k, 2));
      }
    }
    requests.push_back(request.SerializeAsString());
  }
  return requests;
}

// Heap allocations of one frame, per stage, besides TBB's task pool (tbb: its growth, over
// the whole frame; tests/common/heap_counter.h).
struct StageAllocations {
  long parse = 0, decode = 0, pending = 0, engine = 0, response = 0, tbb = 0;
  long total() const { return parse + decode + pending + engine + response; }
};

// Heap allocations of each frame after the warm-up.
std::vector<StageAllocations> AllocationsPerFrame(int guard_rounds) {
  static const std::vector<std::string> requests = HugRequests();
  absl::StatusOr<std::shared_ptr<const CharacterRegistry>> registry = CharacterRegistry::FromModels(
      {Model("average_man"), Model("average_woman"), Model("tall"), Model("heavy")});
  EXPECT_TRUE(registry.ok()) << registry.status();
  if (!registry.ok() || requests.empty()) return {};
  SessionConfig config;
  config.sources[0].character = (*registry)->Find("average_man");
  config.sources[1].character = (*registry)->Find("average_woman");
  config.targets = {(*registry)->Find("tall"), (*registry)->Find("heavy")};
  config.options.guard_rounds = guard_rounds;
  absl::StatusOr<std::unique_ptr<RetargetSessionEngine>> engine = AuraEngineFactory(*registry)();
  EXPECT_TRUE(engine.ok()) << engine.status();
  if (!engine.ok()) return {};
  const absl::Status opened = (*engine)->Open(config);
  EXPECT_TRUE(opened.ok()) << opened;
  if (!opened.ok()) return {};

  // The reactor's per-stream state, recycled across frames.
  PendingFrames pending(StreamPolicy{});
  RequestParser parser;
  SourceFrame decoded, current;
  FrameResult result;
  v1::RetargetResponse response;
  std::string wire(4096, '\0');
  std::stop_source stop;

  std::vector<StageAllocations> per_frame;
  per_frame.reserve(requests.size());
  for (size_t f = 0; f < requests.size(); ++f) {
    StageAllocations n;
    const testing_heap::AllocationCounter frame_allocations;
    const auto non_tbb = [] {
      return testing_heap::Allocations() - testing_heap::TbbAllocations();
    };
    long mark = non_tbb();
    const auto stage = [&](long* out) {
      const long now = non_tbb();
      *out = now - mark;
      mark = now;
    };
    const v1::RetargetRequest* request = parser.Parse(requests[f]);
    EXPECT_NE(request, nullptr);
    if (request == nullptr) return {};
    stage(&n.parse);
    const absl::Status s = DecodeFrame(request->frame(), &config, &decoded);
    EXPECT_TRUE(s.ok()) << s;
    stage(&n.decode);
    pending.Push(decoded);
    EXPECT_TRUE(pending.Pop(&current));
    stage(&n.pending);
    EXPECT_EQ((*engine)->Process(current, stop.get_token(), &result), FrameOutcome::kOk);
    stage(&n.engine);
    response.set_frame_number(current.frame_number);
    response.set_capture_time_us(current.capture_time_us);
    PoseToProto(result.targets[0], response.mutable_target_a());
    PoseToProto(result.targets[1], response.mutable_target_b());
    response.mutable_diagnostics()->set_interaction_points(
        static_cast<uint32_t>(result.diagnostics.interaction_points));
    const size_t bytes = response.ByteSizeLong();
    EXPECT_LE(bytes, wire.size());
    EXPECT_TRUE(response.SerializeToArray(wire.data(), static_cast<int>(wire.size())));
    stage(&n.response);
    n.tbb = frame_allocations.tbb_count();
    if (f >= static_cast<size_t>(kWarmUpFrames)) per_frame.push_back(n);
  }
  return per_frame;
}

void ExpectNoAllocation(const std::vector<StageAllocations>& per_frame) {
  ASSERT_FALSE(per_frame.empty());
  const auto worst = std::max_element(
      per_frame.begin(), per_frame.end(),
      [](const StageAllocations& a, const StageAllocations& b) { return a.total() < b.total(); });
  long tbb = 0;
  for (const StageAllocations& n : per_frame) tbb += n.tbb;
  EXPECT_EQ(worst->total(), 0) << "frame " << kWarmUpFrames + (worst - per_frame.begin()) << " of "
                               << kWarmUpFrames + per_frame.size() << " allocated: parse "
                               << worst->parse << ", decode " << worst->decode << ", pending "
                               << worst->pending << ", engine " << worst->engine << ", response "
                               << worst->response;
  EXPECT_TRUE(testing_heap::TbbPoolSettled(tbb, static_cast<long>(per_frame.size())))
      << tbb << " TBB allocations in " << per_frame.size() << " frames";
}

TEST(ServerFrameAllocation, CaptureRigHugFramesAllocateNothing) {
  ExpectNoAllocation(AllocationsPerFrame(0));
}

TEST(ServerFrameAllocation, CaptureRigHugFramesAllocateNothingWithThePenetrationGuard) {
  ExpectNoAllocation(AllocationsPerFrame(2));
}

}  // namespace
}  // namespace aura::server
