#include "server/proto_convert.h"

namespace aura::server {

void PoseToProto(const Pose& pose, v1::Pose* out) {
  v1::Vec3* root = out->mutable_root_position();
  root->set_x(pose.root_position.x());
  root->set_y(pose.root_position.y());
  root->set_z(pose.root_position.z());
  auto* rotations = out->mutable_rotations();
  if (rotations->size() != kNumJoints) {
    rotations->Clear();
    for (int j = 0; j < kNumJoints; ++j) rotations->Add();
  }
  for (int j = 0; j < kNumJoints; ++j) {
    const Eigen::Quaterniond& q = pose.local_rotations[j];
    v1::Quaternion* o = rotations->Mutable(j);
    o->set_w(q.w());
    o->set_x(q.x());
    o->set_y(q.y());
    o->set_z(q.z());
  }
}

void SummaryToProto(const CharacterModel& m, v1::CharacterSummary* out) {
  out->set_name(m.body.name);
  out->set_family(m.family);
  out->set_height_m(m.body.height_m);
  out->set_mass_kg(m.body.mass_kg);
  out->set_skin_vertices(static_cast<uint32_t>(m.body.skin.V.rows()));
  out->set_skin_triangles(static_cast<uint32_t>(m.body.skin.F.rows()));
  out->set_aura_vertices(static_cast<uint32_t>(m.aura.V.rows()));
  out->set_aura_tetrahedra(static_cast<uint32_t>(m.aura.T.rows()));
}

void CharacterToProto(const CharacterModel& m, bool include_skin, v1::Character* out) {
  SummaryToProto(m, out->mutable_summary());
  const Skeleton& skeleton = m.body.skeleton;
  v1::SkeletonData* s = out->mutable_skeleton();
  for (int j = 0; j < kNumJoints; ++j) {
    s->add_joint_names(std::string(kJointNames[j]));
    s->add_parents(kJointParents[j]);
    for (int k = 0; k < 3; ++k) s->add_rest_positions_m(skeleton.rest_positions(j, k));
  }
  PoseToProto(Pose::Rest(skeleton), out->mutable_rest_pose());
  for (double l : skeleton.BoneLengths()) out->add_bone_lengths_m(l);
  if (include_skin) {
    const TriMesh& skin = m.body.skin;
    v1::TriangleMeshData* mesh = out->mutable_rest_skin();
    mesh->mutable_positions_m()->Reserve(static_cast<int>(skin.V.size()));
    for (Eigen::Index v = 0; v < skin.V.rows(); ++v) {
      for (int k = 0; k < 3; ++k) mesh->add_positions_m(skin.V(v, k));
    }
    mesh->mutable_triangles()->Reserve(static_cast<int>(skin.F.size()));
    for (Eigen::Index f = 0; f < skin.F.rows(); ++f) {
      for (int k = 0; k < 3; ++k) mesh->add_triangles(static_cast<uint32_t>(skin.F(f, k)));
    }
  }
}

}  // namespace aura::server
