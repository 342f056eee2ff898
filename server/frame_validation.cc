#include "server/frame_validation.h"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace aura::server {
namespace {

using v1::SourcePose;

const char* PersonField(int person) { return person == 0 ? "source_a" : "source_b"; }

bool Finite(double v) { return std::isfinite(v); }

// "" if v is a usable coordinate, else why not.
std::string CheckCoordinate(double v) {
  if (!Finite(v)) return absl::StrCat(v, " is not finite");
  if (std::abs(v) > kMaxCoordinateM) {
    return absl::StrCat(v, " m is beyond the +-", kMaxCoordinateM, " m capture volume");
  }
  return "";
}

absl::Status FrameError(uint64_t frame, int person, absl::string_view field,
                        absl::string_view what) {
  return absl::InvalidArgumentError(
      absl::StrCat("frame ", frame, ": ", PersonField(person), ".", field, ": ", what));
}

// `index` >= 0: the field is element `index` of a repeated field (its name formatted only on
// the error path, so a valid frame allocates nothing).
absl::Status DecodeVec3(const v1::Vec3& in, uint64_t frame, int person, absl::string_view field,
                        Eigen::Vector3d* out, int index = -1) {
  const double xyz[3] = {in.x(), in.y(), in.z()};
  static constexpr const char* kAxis[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    if (std::string why = CheckCoordinate(xyz[k]); !why.empty()) {
      const std::string element = index < 0 ? "" : absl::StrCat("[", index, "]");
      return FrameError(frame, person, absl::StrCat(field, element, ".", kAxis[k]), why);
    }
  }
  *out = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
  return absl::OkStatus();
}

absl::Status DecodeRotations(const SourcePose& in, uint64_t frame, int person,
                             SourcePoseInput* out) {
  if (in.rotations_size() != kNumJoints) {
    return FrameError(frame, person, "rotations",
                      absl::StrCat("has ", in.rotations_size(), " quaternions, expected ",
                                   kNumJoints, " (one per canonical joint)"));
  }
  if (absl::Status s = DecodeVec3(in.root_position(), frame, person, "root_position",
                                  &out->pose.root_position);
      !s.ok()) {
    return s;
  }
  for (int j = 0; j < kNumJoints; ++j) {
    const v1::Quaternion& q = in.rotations(j);
    if (!Finite(q.w()) || !Finite(q.x()) || !Finite(q.y()) || !Finite(q.z())) {
      return FrameError(frame, person, absl::StrCat("rotations[", j, "]"),
                        absl::StrFormat("(%g, %g, %g, %g) is not finite", q.w(), q.x(), q.y(),
                                        q.z()));
    }
    Eigen::Quaterniond r(q.w(), q.x(), q.y(), q.z());
    const double norm = r.norm();
    if (!(std::abs(norm - 1) <= kQuaternionNormTolerance)) {
      return FrameError(frame, person, absl::StrCat("rotations[", j, "]"),
                        absl::StrFormat("quaternion norm %.6g is not within %g of 1", norm,
                                        kQuaternionNormTolerance));
    }
    out->pose.local_rotations[j] = Eigen::Quaterniond(r.coeffs() / norm);
  }
  out->kind = SourcePoseInput::Kind::kRotations;
  return absl::OkStatus();
}

absl::Status DecodePositions(const SourcePose& in, uint64_t frame, int person,
                             const SessionConfig* session, SourcePoseInput* out) {
  if (!FromProto(in.layout(), &out->layout)) {
    return FrameError(frame, person, "layout",
                      absl::StrCat("joint_positions need a layout (CANONICAL_52, KINECT_V2_25 "
                                   "or AZURE_KINECT_32), got ",
                                   LayoutName(in.layout())));
  }
  const int expected = JointCount(out->layout);
  if (in.joint_positions_size() != expected) {
    return FrameError(frame, person, "joint_positions",
                      absl::StrCat("has ", in.joint_positions_size(), " positions, layout ",
                                   v1::JointLayout_Name(in.layout()), " has ", expected));
  }
  if (session != nullptr) {
    const auto& described = session->sources[person].skeleton;
    if (described && !described->rest_positions.empty() && described->layout != out->layout) {
      return FrameError(frame, person, "layout",
                        absl::StrCat(v1::JointLayout_Name(in.layout()),
                                     " differs from the layout of the session's source "
                                     "skeleton description"));
    }
  }
  for (int i = 0; i < expected; ++i) {
    if (absl::Status s = DecodeVec3(in.joint_positions(i), frame, person, "joint_positions",
                                    &out->positions[i], i);
        !s.ok()) {
      return s;
    }
  }
  out->num_positions = expected;
  out->kind = SourcePoseInput::Kind::kJointPositions;
  return absl::OkStatus();
}

absl::Status DecodePose(const SourcePose& in, uint64_t frame, int person,
                        const SessionConfig* session, SourcePoseInput* out) {
  const bool rotations = in.rotations_size() > 0;
  const bool positions = in.joint_positions_size() > 0;
  if (rotations && positions) {
    return FrameError(frame, person, "rotations",
                      "rotations and joint_positions are both set; send exactly one");
  }
  if (!rotations && !positions) {
    return FrameError(frame, person, "rotations",
                      "neither rotations nor joint_positions is set");
  }
  return rotations ? DecodeRotations(in, frame, person, out)
                   : DecodePositions(in, frame, person, session, out);
}

}  // namespace

bool FromProto(v1::JointLayout in, JointLayout* out) {
  switch (in) {
    case v1::CANONICAL_52: *out = JointLayout::kCanonical52; return true;
    case v1::KINECT_V2_25: *out = JointLayout::kKinectV2_25; return true;
    case v1::AZURE_KINECT_32: *out = JointLayout::kAzureKinect32; return true;
    default: return false;
  }
}

std::string LayoutName(v1::JointLayout layout) {
  if (!v1::JointLayout_IsValid(layout)) return absl::StrCat("unknown value ", layout);
  return v1::JointLayout_Name(layout);
}

absl::Status CheckRequestOrder(bool session_open, uint64_t index,
                               const v1::RetargetRequest& request) {
  switch (request.kind_case()) {
    case v1::RetargetRequest::kSession:
      if (session_open) {
        return absl::FailedPreconditionError(absl::StrCat(
            "request ", index, ": a second session message; a stream carries one session "
            "(open a new stream for another)"));
      }
      return absl::OkStatus();
    case v1::RetargetRequest::kFrame:
      if (!session_open) {
        return absl::FailedPreconditionError(absl::StrCat(
            "frame ", request.frame().frame_number(), " arrived before the session message; "
            "the first request of a stream must set `session`"));
      }
      return absl::OkStatus();
    default:
      return absl::InvalidArgumentError(
          absl::StrCat("request ", index, ": neither `session` nor `frame` is set"));
  }
}

absl::Status DecodeFrame(const v1::SourceFrame& in, const SessionConfig* session,
                         SourceFrame* out) {
  out->frame_number = in.frame_number();
  out->capture_time_us = in.capture_time_us();
  if (absl::Status s = DecodePose(in.source_a(), in.frame_number(), 0, session, &out->sources[0]);
      !s.ok()) {
    return s;
  }
  return DecodePose(in.source_b(), in.frame_number(), 1, session, &out->sources[1]);
}

}  // namespace aura::server
