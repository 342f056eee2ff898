// Conversions between the engine's plain structs and the wire messages (outbound only: the
// inbound direction is validation, frame_validation.h and session_validation.h).
#pragma once

#include "aura/v1/retarget_service.pb.h"
#include "core/character/character_model.h"
#include "core/skeleton/skeleton.h"

namespace aura::server {

// Writes `pose` into `out`, reusing its 52 Quaternion sub-messages when present, so a
// recycled response message costs no allocation.
void PoseToProto(const Pose& pose, aura::v1::Pose* out);

void SummaryToProto(const CharacterModel& model, aura::v1::CharacterSummary* out);
// Skeleton, rest pose, bone lengths, and the rest skin when include_skin.
void CharacterToProto(const CharacterModel& model, bool include_skin, aura::v1::Character* out);

}  // namespace aura::server
