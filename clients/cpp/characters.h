// Characters as the client sees them: fetched once per run with GetCharacter and turned back
// into the engine's Skeleton, so that source motion can be mapped onto the source actor's
// skeleton and the answers written as BVH on each target's own bone lengths.
#pragma once

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "aura/v1/retarget_service.grpc.pb.h"
#include "clients/cpp/client_channel.h"
#include "core/skeleton/skeleton.h"

namespace aura::client {

struct FetchedCharacter {
  std::string name;
  std::string family;
  Skeleton skeleton;  // rest joint positions, metres
};

// GetCharacter without the skin. NOT_FOUND for an unknown name; INVALID_ARGUMENT when the
// server's joint table is not the canonical one this client was built with.
absl::StatusOr<FetchedCharacter> FetchCharacter(const Connection& connection,
                                                aura::v1::Retargeter::Stub& stub,
                                                const std::string& name);

// The family template ("template_*" of `family`) the server fits described skeletons with.
absl::StatusOr<FetchedCharacter> FetchFamilyTemplate(const Connection& connection,
                                                     aura::v1::Retargeter::Stub& stub,
                                                     const std::string& family);

// Wire <-> engine poses. PoseFromProto expects exactly 52 rotations.
void PoseToProto(const Pose& pose, aura::v1::Pose* out);
void SourcePoseToProto(const Pose& pose, aura::v1::SourcePose* out);
absl::StatusOr<Pose> PoseFromProto(const aura::v1::Pose& pose);

}  // namespace aura::client
