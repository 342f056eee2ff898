// Boundary checks of the Retarget stream: request order and frame decoding. Every bad input
// becomes a status whose message names the frame and the field ("frame 12:
// source_a.rotations[7]: quaternion norm 1.8 is not within 0.001 of 1"), so a client author
// can fix it from the message alone. Strings are formatted only on the error path.
#pragma once

#include <cstdint>

#include "absl/status/status.h"
#include "aura/v1/retarget_service.pb.h"
#include "server/retarget_engine.h"

namespace aura::server {

// Quaternions within this of unit norm are normalised; others are rejected (a norm that far
// off is a bug in the sender, not rounding, and normalising it would hide the bug).
inline constexpr double kQuaternionNormTolerance = 1e-3;
// Positions beyond this, metres, from the origin in any axis are absurd for a capture volume.
inline constexpr double kMaxCoordinateM = 1000;

// The request's place in the stream: the first must be a session, the others frames.
// `index` counts requests from 0. FAILED_PRECONDITION for a frame before the session or a
// second session; INVALID_ARGUMENT for a request with neither set.
absl::Status CheckRequestOrder(bool session_open, uint64_t index,
                               const aura::v1::RetargetRequest& request);

// Decodes `in` into `out` (fixed-size, so nothing is allocated on success), normalising
// quaternions. `session` (may be null) adds the session's constraints: a source described in
// a capture layout must send joint positions in that layout. INVALID_ARGUMENT on any error;
// `out` is then unspecified.
absl::Status DecodeFrame(const aura::v1::SourceFrame& in, const SessionConfig* session,
                         SourceFrame* out);

// Maps the wire enum; false for JOINT_LAYOUT_UNSPECIFIED and unknown values.
bool FromProto(aura::v1::JointLayout in, JointLayout* out);
// For messages: the value's name, or "unknown value N" for a number the enum does not have.
std::string LayoutName(aura::v1::JointLayout layout);

}  // namespace aura::server
