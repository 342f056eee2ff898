#include "core/character/character_codec.h"

#include "absl/strings/str_cat.h"
#include "core/asset/asset_file.h"

namespace aura {
namespace {

// Names written beside each part's cylinders, for readers in other languages.
constexpr std::array<std::string_view, kNumBodyParts> kPartNames = {
    "pelvis",         "spine",          "chest",         "head",
    "left_upper_arm", "right_upper_arm", "left_forearm", "right_forearm",
    "left_hand",      "right_hand",     "left_thigh",    "right_thigh",
    "left_shin",      "right_shin",     "left_foot",     "right_foot",
};

template <class Matrix, class Field>
void PutMatrix(const Matrix& m, Field* out) {
  out->Reserve(static_cast<int>(m.size()));
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    for (Eigen::Index c = 0; c < m.cols(); ++c) out->Add(m(r, c));
  }
}

// Reads a flat repeated field into a #rows x cols matrix; fails unless the size divides.
template <class Matrix, class Field>
absl::Status GetMatrix(const Field& in, int cols, const std::string& field, Matrix* m) {
  if (in.size() % cols != 0) {
    return absl::InvalidArgumentError(
        absl::StrCat(field, ": ", in.size(), " values, not a multiple of ", cols));
  }
  m->resize(in.size() / cols, cols);
  for (int i = 0; i < in.size(); ++i) (*m)(i / cols, i % cols) = in.Get(i);
  return absl::OkStatus();
}

void PutWeights(const SkinWeights& w, aura::v1::SkinWeightsData* out) {
  PutMatrix(w.joints, out->mutable_joints());
  PutMatrix(w.weights, out->mutable_weights());
}

absl::Status GetWeights(const aura::v1::SkinWeightsData& in, int num_vertices,
                        const std::string& field, SkinWeights* w) {
  if (auto s = GetMatrix(in.joints(), 4, absl::StrCat(field, ".joints"), &w->joints); !s.ok())
    return s;
  if (auto s = GetMatrix(in.weights(), 4, absl::StrCat(field, ".weights"), &w->weights); !s.ok())
    return s;
  if (w->NumVertices() != num_vertices || w->weights.rows() != num_vertices) {
    return absl::InvalidArgumentError(absl::StrCat(field, ": weights for ", w->NumVertices(),
                                                   " vertices, expected ", num_vertices));
  }
  if (std::string err = ValidateSkinWeights(*w, 1e-6); !err.empty()) {
    return absl::InvalidArgumentError(absl::StrCat(field, ": ", err));
  }
  return absl::OkStatus();
}

template <class Indices>
absl::Status CheckIndices(const Indices& idx, int limit, const std::string& field) {
  if (idx.size() > 0 && (idx.minCoeff() < 0 || idx.maxCoeff() >= limit)) {
    return absl::InvalidArgumentError(
        absl::StrCat(field, ": vertex index out of range [0, ", limit, ")"));
  }
  return absl::OkStatus();
}

void PutCylinder(const BoneCylinder& c, aura::v1::BoneCylinderData* out) {
  out->set_joint(c.joint);
  for (int i = 0; i < 3; ++i) out->add_axis_origin_m(c.axis_origin_bone[i]);
  for (int i = 0; i < 3; ++i) out->add_axis_direction(c.axis_dir_bone[i]);
  out->set_radius_m(c.radius_m);
  out->set_min_t_m(c.min_t_m);
  out->set_max_t_m(c.max_t_m);
}

absl::Status GetCylinder(const aura::v1::BoneCylinderData& in, const std::string& field,
                         BoneCylinder* c) {
  if (in.axis_origin_m_size() != 3 || in.axis_direction_size() != 3 ||
      in.joint() >= static_cast<uint32_t>(kNumJoints) || !(in.radius_m() >= 0)) {
    return absl::InvalidArgumentError(absl::StrCat(field, ": malformed cylinder"));
  }
  c->joint = static_cast<int>(in.joint());
  for (int i = 0; i < 3; ++i) c->axis_origin_bone[i] = in.axis_origin_m(i);
  for (int i = 0; i < 3; ++i) c->axis_dir_bone[i] = in.axis_direction(i);
  c->radius_m = in.radius_m();
  c->min_t_m = in.min_t_m();
  c->max_t_m = in.max_t_m();
  return absl::OkStatus();
}

#define AURA_RETURN_IF_ERROR(expr)           \
  do {                                       \
    if (absl::Status _s = (expr); !_s.ok()) { \
      return _s;                             \
    }                                        \
  } while (0)

}  // namespace

aura::v1::CharacterAsset ToAssetProto(const CharacterModel& m) {
  aura::v1::CharacterAsset a;
  a.set_schema_version(kCharacterSchemaVersion);
  a.set_name(m.body.name);
  a.set_height_m(m.body.height_m);
  a.set_mass_kg(m.body.mass_kg);
  auto* sk = a.mutable_skeleton();
  for (int j = 0; j < kNumJoints; ++j) {
    sk->add_joint_names(std::string(kJointNames[j]));
    sk->add_parents(kJointParents[j]);
  }
  PutMatrix(m.body.skeleton.rest_positions, sk->mutable_rest_positions_m());
  PutMatrix(m.body.skin.V, a.mutable_skin()->mutable_positions_m());
  PutMatrix(m.body.skin.F, a.mutable_skin()->mutable_triangles());
  PutWeights(m.body.weights, a.mutable_skin_weights());

  auto* au = a.mutable_aura();
  PutMatrix(m.aura.V, au->mutable_positions_m());
  au->set_num_skin_vertices(m.aura.num_skin_vertices);
  PutMatrix(m.aura.T, au->mutable_tetrahedra());
  PutMatrix(m.aura.outer_faces, au->mutable_outer_triangles());
  PutMatrix(m.aura.rest_signed_distance, au->mutable_rest_signed_distance_m());
  PutWeights(m.aura.weights, au->mutable_weights());
  au->set_vertex_part(std::string(m.aura.vertex_part.begin(), m.aura.vertex_part.end()));
  au->set_tet_part(std::string(m.aura.tet_part.begin(), m.aura.tet_part.end()));
  au->set_offset_distance_m(m.aura_offset_m);
  au->set_pruned_tetrahedra(static_cast<uint32_t>(m.aura.pruned_tets));

  for (int p = 0; p < kNumBodyParts; ++p) {
    auto* part = a.add_parts();
    part->set_name(std::string(kPartNames[p]));
    PutCylinder(m.cylinders.inner[p], part->mutable_skin_cylinder());
    PutCylinder(m.cylinders.outer[p], part->mutable_aura_cylinder());
  }
  a.mutable_build()->set_family(m.family);
  a.mutable_build()->set_builder("aura-build 0.1");
  a.mutable_build()->set_build_seconds(m.build_seconds);
  return a;
}

absl::StatusOr<CharacterModel> FromAssetProto(const aura::v1::CharacterAsset& a) {
  if (a.schema_version() == 0 || a.schema_version() > kCharacterSchemaVersion) {
    return absl::FailedPreconditionError(
        absl::StrCat("schema_version ", a.schema_version(), " is not one this build reads (1..",
                     kCharacterSchemaVersion, "); rebuild the asset"));
  }
  CharacterModel m;
  m.body.name = a.name();
  m.body.height_m = a.height_m();
  m.body.mass_kg = a.mass_kg();
  const auto& sk = a.skeleton();
  if (sk.joint_names_size() != kNumJoints || sk.rest_positions_m_size() != 3 * kNumJoints) {
    return absl::InvalidArgumentError(absl::StrCat("skeleton: ", sk.joint_names_size(),
                                                   " joints, expected ", kNumJoints));
  }
  for (int j = 0; j < kNumJoints; ++j) {
    if (sk.joint_names(j) != kJointNames[j] || sk.parents(j) != kJointParents[j]) {
      return absl::InvalidArgumentError(absl::StrCat("skeleton: joint ", j, " is '",
                                                     sk.joint_names(j), "', expected '",
                                                     std::string(kJointNames[j]), "' (not canonical)"));
    }
    for (int c = 0; c < 3; ++c) m.body.skeleton.rest_positions(j, c) = sk.rest_positions_m(3 * j + c);
  }
  AURA_RETURN_IF_ERROR(GetMatrix(a.skin().positions_m(), 3, "skin.positions_m", &m.body.skin.V));
  AURA_RETURN_IF_ERROR(GetMatrix(a.skin().triangles(), 3, "skin.triangles", &m.body.skin.F));
  const int nv = static_cast<int>(m.body.skin.V.rows());
  AURA_RETURN_IF_ERROR(CheckIndices(m.body.skin.F, nv, "skin.triangles"));
  AURA_RETURN_IF_ERROR(GetWeights(a.skin_weights(), nv, "skin_weights", &m.body.weights));

  const auto& au = a.aura();
  AURA_RETURN_IF_ERROR(GetMatrix(au.positions_m(), 3, "aura.positions_m", &m.aura.V));
  AURA_RETURN_IF_ERROR(GetMatrix(au.tetrahedra(), 4, "aura.tetrahedra", &m.aura.T));
  AURA_RETURN_IF_ERROR(GetMatrix(au.outer_triangles(), 3, "aura.outer_triangles",
                                 &m.aura.outer_faces));
  const int na = static_cast<int>(m.aura.V.rows());
  AURA_RETURN_IF_ERROR(CheckIndices(m.aura.T, na, "aura.tetrahedra"));
  AURA_RETURN_IF_ERROR(CheckIndices(m.aura.outer_faces, na, "aura.outer_triangles"));
  m.aura.num_skin_vertices = static_cast<int>(au.num_skin_vertices());
  if (m.aura.num_skin_vertices != nv || na < nv) {
    return absl::InvalidArgumentError(absl::StrCat("aura.num_skin_vertices is ",
                                                   m.aura.num_skin_vertices, ", the skin has ",
                                                   nv, " vertices"));
  }
  if (au.rest_signed_distance_m_size() != na) {
    return absl::InvalidArgumentError("aura.rest_signed_distance_m: one value per vertex needed");
  }
  m.aura.rest_signed_distance =
      Eigen::Map<const Eigen::VectorXd>(au.rest_signed_distance_m().data(), na);
  AURA_RETURN_IF_ERROR(GetWeights(au.weights(), na, "aura.weights", &m.aura.weights));
  if (static_cast<int>(au.vertex_part().size()) != na ||
      static_cast<int>(au.tet_part().size()) != m.aura.T.rows()) {
    return absl::InvalidArgumentError("aura.vertex_part/tet_part: one byte per vertex/tet needed");
  }
  m.aura.vertex_part.assign(au.vertex_part().begin(), au.vertex_part().end());
  m.aura.tet_part.assign(au.tet_part().begin(), au.tet_part().end());
  m.aura_offset_m = au.offset_distance_m();
  m.aura.pruned_tets = static_cast<int>(au.pruned_tetrahedra());

  if (a.parts_size() != kNumBodyParts) {
    return absl::InvalidArgumentError(
        absl::StrCat("parts: ", a.parts_size(), " body parts, expected ", kNumBodyParts));
  }
  for (int p = 0; p < kNumBodyParts; ++p) {
    AURA_RETURN_IF_ERROR(GetCylinder(a.parts(p).skin_cylinder(),
                                     absl::StrCat("parts[", p, "].skin_cylinder"),
                                     &m.cylinders.inner[p]));
    AURA_RETURN_IF_ERROR(GetCylinder(a.parts(p).aura_cylinder(),
                                     absl::StrCat("parts[", p, "].aura_cylinder"),
                                     &m.cylinders.outer[p]));
  }
  m.family = a.build().family();
  m.build_seconds = a.build().build_seconds();
  return m;
}

absl::Status SaveCharacterModel(const CharacterModel& model, const std::string& path) {
  std::string bytes;
  if (!ToAssetProto(model).SerializeToString(&bytes)) {
    return absl::InternalError(absl::StrCat(path, ": cannot serialize ", model.body.name));
  }
  return WriteAssetPayload(path, bytes);
}

absl::StatusOr<CharacterModelPtr> LoadCharacterModel(const std::string& path) {
  absl::StatusOr<std::string> payload = ReadAssetPayload(path);
  if (!payload.ok()) return payload.status();
  aura::v1::CharacterAsset asset;
  if (!asset.ParseFromString(*payload)) {
    return absl::DataLossError(absl::StrCat(path, ": payload is not a CharacterAsset message"));
  }
  absl::StatusOr<CharacterModel> model = FromAssetProto(asset);
  if (!model.ok()) {
    return absl::Status(model.status().code(), absl::StrCat(path, ": ", model.status().message()));
  }
  return std::make_shared<const CharacterModel>(std::move(*model));
}

}  // namespace aura
