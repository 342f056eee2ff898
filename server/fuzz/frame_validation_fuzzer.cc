// libFuzzer target over what a client controls on a Retarget stream: the bytes of each
// request, and their order. The input is split into requests by a two-byte little-endian length prefix
// (so the fuzzer can reach "session, then frames"), each parsed as a RetargetRequest and
// run through the server's own boundary checks: CheckRequestOrder, DecodeSession against a
// registry of two characters, DecodeFrame and the pending-frame queue. Properties checked
// beyond "no crash, no sanitizer report": every accepted frame holds unit, finite
// quaternions and finite, bounded positions; every error carries a message.
//
//   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DAURA_FUZZ=ON ...
//   build-fuzz/bin/frame_validation_fuzzer -max_total_time=60
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <memory>

#include "server/character_registry.h"
#include "server/frame_validation.h"
#include "server/pending_frames.h"
#include "server/session_validation.h"

namespace {

using namespace aura;
using namespace aura::server;

const CharacterRegistry& Registry() {
  static const std::shared_ptr<const CharacterRegistry> registry = [] {
    std::vector<CharacterModelPtr> models;
    for (const char* name : {"a", "b"}) {
      auto m = std::make_shared<CharacterModel>();
      m->body.name = name;
      models.push_back(m);
    }
    return *CharacterRegistry::FromModels(std::move(models));
  }();
  return *registry;
}

void Require(bool condition) {
  if (!condition) std::abort();
}

void CheckAccepted(const SourceFrame& f) {
  for (const SourcePoseInput& p : f.sources) {
    if (p.kind == SourcePoseInput::Kind::kRotations) {
      Require(p.pose.root_position.allFinite());
      for (const Eigen::Quaterniond& q : p.pose.local_rotations) {
        Require(q.coeffs().allFinite() && std::abs(q.norm() - 1) < 1e-9);
      }
    } else {
      Require(p.num_positions == JointCount(p.layout));
      for (int i = 0; i < p.num_positions; ++i) {
        Require(p.positions[i].allFinite() &&
                p.positions[i].cwiseAbs().maxCoeff() <= kMaxCoordinateM);
      }
    }
  }
}

}  // namespace

// Protobuf logs every invalid UTF-8 string it refuses; at thousands of inputs a second
// that noise hides the fuzzer's own output.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  google::protobuf::SetLogHandler(nullptr);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  bool session_open = false;
  SessionConfig config;
  StreamPolicy policy;
  PendingFrames pending;
  static SourceFrame decoded, popped;  // large: keep them off the stack
  aura::v1::RetargetRequest request;
  uint64_t index = 0;
  while (size >= 2) {
    const size_t n = std::min<size_t>(data[0] | (size_t{data[1]} << 8), size - 2);
    const uint8_t* bytes = data + 2;
    data += 2 + n;
    size -= 2 + n;
    if (!request.ParseFromArray(bytes, static_cast<int>(n))) return 0;  // gRPC would reject
    absl::Status s = CheckRequestOrder(session_open, index++, request);
    if (s.ok() && request.has_session()) {
      s = DecodeSession(request.session(), Registry(), &config, &policy);
      if (s.ok()) {
        Require(config.targets[0] != nullptr && config.targets[1] != nullptr);
        Require(policy.queue_capacity >= 1 && policy.queue_capacity <= kMaxQueueCapacity);
        // Small rings only: the fuzzer is after logic errors, not big allocations.
        policy.queue_capacity = std::min(policy.queue_capacity, 4);
        pending = PendingFrames(policy);
        session_open = true;
      }
    } else if (s.ok()) {
      s = DecodeFrame(request.frame(), &config, &decoded);
      if (s.ok()) {
        CheckAccepted(decoded);
        if (pending.Push(decoded) == PendingFrames::PushResult::kFull) {
          Require(pending.Pop(&popped));
          CheckAccepted(popped);
        }
      }
    }
    if (!s.ok()) {
      Require(!s.message().empty());
      return 0;  // the stream ends at its first error
    }
  }
  return 0;
}
