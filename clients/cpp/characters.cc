#include "clients/cpp/characters.h"

#include <chrono>

#include "absl/strings/str_cat.h"

namespace aura::client {
namespace {

constexpr std::chrono::seconds kCallDeadline(30);

void QuaternionToProto(const Eigen::Quaterniond& q, aura::v1::Quaternion* out) {
  out->set_w(q.w());
  out->set_x(q.x());
  out->set_y(q.y());
  out->set_z(q.z());
}

void Vec3ToProto(const Eigen::Vector3d& v, aura::v1::Vec3* out) {
  out->set_x(v.x());
  out->set_y(v.y());
  out->set_z(v.z());
}

// Rewrites the repeated field in place so that a recycled request allocates nothing.
template <typename Repeated>
void FillRotations(const Pose& pose, Repeated* rotations) {
  while (rotations->size() < kNumJoints) rotations->Add();
  for (int j = 0; j < kNumJoints; ++j) QuaternionToProto(pose.local_rotations[j], rotations->Mutable(j));
}

}  // namespace

absl::StatusOr<FetchedCharacter> FetchCharacter(const Connection& connection,
                                                aura::v1::Retargeter::Stub& stub,
                                                const std::string& name) {
  aura::v1::GetCharacterRequest request;
  request.set_name(name);
  aura::v1::Character reply;
  auto ctx = connection.Context(kCallDeadline);
  if (grpc::Status s = stub.GetCharacter(ctx.get(), request, &reply); !s.ok()) {
    return FromGrpc(s, "GetCharacter " + name);
  }
  const aura::v1::SkeletonData& data = reply.skeleton();
  if (data.joint_names_size() != kNumJoints || data.rest_positions_m_size() != 3 * kNumJoints) {
    return absl::InvalidArgumentError(absl::StrCat("character ", name, ": ", data.joint_names_size(),
                                                   " joints, this client expects ", kNumJoints));
  }
  FetchedCharacter out{reply.summary().name(), reply.summary().family(), {}};
  for (int j = 0; j < kNumJoints; ++j) {
    if (data.joint_names(j) != kJointNames[j]) {
      return absl::InvalidArgumentError(absl::StrCat("character ", name, ": joint ", j, " is '",
                                                     data.joint_names(j), "', expected '",
                                                     std::string(kJointNames[j]), "'"));
    }
    for (int k = 0; k < 3; ++k) out.skeleton.rest_positions(j, k) = data.rest_positions_m(3 * j + k);
  }
  return out;
}

absl::StatusOr<FetchedCharacter> FetchFamilyTemplate(const Connection& connection,
                                                     aura::v1::Retargeter::Stub& stub,
                                                     const std::string& family) {
  aura::v1::ListCharactersResponse list;
  auto ctx = connection.Context(kCallDeadline);
  if (grpc::Status s = stub.ListCharacters(ctx.get(), {}, &list); !s.ok()) {
    return FromGrpc(s, "ListCharacters");
  }
  for (const aura::v1::CharacterSummary& c : list.characters()) {
    if (c.family() == family && c.name().rfind("template_", 0) == 0) {
      return FetchCharacter(connection, stub, c.name());
    }
  }
  return absl::NotFoundError("the server has no template character of family '" + family + "'");
}

void PoseToProto(const Pose& pose, aura::v1::Pose* out) {
  Vec3ToProto(pose.root_position, out->mutable_root_position());
  FillRotations(pose, out->mutable_rotations());
}

void SourcePoseToProto(const Pose& pose, aura::v1::SourcePose* out) {
  Vec3ToProto(pose.root_position, out->mutable_root_position());
  FillRotations(pose, out->mutable_rotations());
}

absl::StatusOr<Pose> PoseFromProto(const aura::v1::Pose& in) {
  if (in.rotations_size() != kNumJoints) {
    return absl::InvalidArgumentError(absl::StrCat("pose with ", in.rotations_size(), " rotations"));
  }
  Pose pose;
  pose.root_position = {in.root_position().x(), in.root_position().y(), in.root_position().z()};
  for (int j = 0; j < kNumJoints; ++j) {
    const aura::v1::Quaternion& q = in.rotations(j);
    pose.local_rotations[j] = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z());
  }
  return pose;
}

}  // namespace aura::client
