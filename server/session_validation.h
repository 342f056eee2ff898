// Validation of a Retarget stream's session message, once, when it opens: character names
// resolved against the registry, the message's settings applied to SessionOptions' defaults
// (the batch program's too) and checked by SessionOptions::Validate, the overload policy
// fixed. Errors name the field: INVALID_ARGUMENT for bad values, NOT_FOUND for unknown
// characters.
#pragma once

#include <string>
#include <string_view>

#include "absl/status/status.h"
#include "aura/v1/retarget_service.pb.h"
#include "server/character_registry.h"
#include "server/retarget_engine.h"

namespace aura::server {

// How a stream handles frames it cannot solve as fast as they arrive (pending_frames.h).
struct StreamPolicy {
  enum class Overload { kLatestOnly, kQueue };
  Overload overload = Overload::kLatestOnly;
  int queue_capacity = 1;  // frames that may wait; 1 under kLatestOnly
};

inline constexpr int kDefaultQueueCapacity = 64;
inline constexpr int kMaxQueueCapacity = 1024;
inline constexpr size_t kMaxLabelBytes = 128;
inline constexpr size_t kMaxNameBytes = 256;
inline constexpr size_t kMaxEchoedNameBytes = 64;  // of a name quoted in an error message
inline constexpr int kMaxGuardRounds = 4;  // SessionOpen.penetration_guard_rounds

// A client's name as an error message quotes it: the first kMaxEchoedNameBytes (cut at a
// UTF-8 character boundary), then "..." if it was longer.
std::string EchoName(std::string_view name);

absl::Status DecodeSession(const aura::v1::SessionOpen& in, const CharacterRegistry& registry,
                           SessionConfig* config, StreamPolicy* policy);

}  // namespace aura::server
