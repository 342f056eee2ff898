#include "core/character/character_codec.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace aura {
namespace {

// A tiny but structurally complete model: a tetrahedron "skin" whose aura is one outer vertex
// per face... kept minimal: 4 skin vertices, 1 extra vertex, 2 tets.
CharacterModel TinyModel() {
  CharacterModel m;
  m.body.name = "tiny";
  m.body.height_m = 1.5;
  m.body.mass_kg = 50;
  for (int j = 0; j < kNumJoints; ++j) m.body.skeleton.rest_positions.row(j) << 0.01 * j, j, 0;
  m.body.skin.V.resize(4, 3);
  m.body.skin.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  m.body.skin.F.resize(4, 3);
  m.body.skin.F << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
  m.body.weights.Resize(4);
  m.body.weights.weights.col(0).setOnes();
  m.body.weights.joints(2, 0) = 7;
  m.aura.V.resize(5, 3);
  m.aura.V << m.body.skin.V, Eigen::RowVector3d(1, 1, 1);
  m.aura.num_skin_vertices = 4;
  m.aura.T.resize(2, 4);
  m.aura.T << 0, 1, 2, 3, 1, 2, 3, 4;
  m.aura.outer_faces.resize(1, 3);
  m.aura.outer_faces << 1, 2, 4;
  m.aura.rest_signed_distance = Eigen::VectorXd::LinSpaced(5, 0, 0.1);
  m.aura.weights.Resize(5);
  m.aura.weights.weights.col(0).setConstant(0.75);
  m.aura.weights.weights.col(1).setConstant(0.25);
  m.aura.weights.joints.col(1).setConstant(3);
  m.aura.vertex_part = {0, 1, 2, 3, 4};
  m.aura.tet_part = {5, 6};
  m.aura.pruned_tets = 3;
  m.aura_offset_m = 0.12;
  for (int p = 0; p < kNumBodyParts; ++p) {
    m.cylinders.inner[p].joint = p;
    m.cylinders.inner[p].radius_m = 0.1 + p;
    m.cylinders.outer[p].axis_origin_bone = Eigen::Vector3d(1, 2, 3);
    m.cylinders.outer[p].max_t_m = 0.5;
  }
  m.family = "test";
  m.build_seconds = 1.25;
  return m;
}

TEST(CharacterCodec, RoundTripsEveryField) {
  const CharacterModel m = TinyModel();
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("aura_codec_" + std::to_string(::getpid()) + ".aura"))
                               .string();
  ASSERT_TRUE(SaveCharacterModel(m, path).ok());
  auto loaded = LoadCharacterModel(path);
  std::filesystem::remove(path);
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  const CharacterModel& r = **loaded;
  EXPECT_EQ(r.body.name, "tiny");
  EXPECT_EQ(r.body.height_m, 1.5);
  EXPECT_EQ(r.body.skeleton.rest_positions, m.body.skeleton.rest_positions);
  EXPECT_EQ(r.body.skin.V, m.body.skin.V);
  EXPECT_EQ(r.body.skin.F, m.body.skin.F);
  EXPECT_EQ(r.body.weights.joints, m.body.weights.joints);
  EXPECT_EQ(r.aura.V, m.aura.V);
  EXPECT_EQ(r.aura.T, m.aura.T);
  EXPECT_EQ(r.aura.outer_faces, m.aura.outer_faces);
  EXPECT_EQ(r.aura.rest_signed_distance, m.aura.rest_signed_distance);
  EXPECT_EQ(r.aura.weights.weights, m.aura.weights.weights);
  EXPECT_EQ(r.aura.vertex_part, m.aura.vertex_part);
  EXPECT_EQ(r.aura.tet_part, m.aura.tet_part);
  EXPECT_EQ(r.aura.pruned_tets, 3);
  EXPECT_EQ(r.aura_offset_m, 0.12);
  EXPECT_EQ(r.cylinders.inner[5].joint, 5);
  EXPECT_EQ(r.cylinders.inner[5].radius_m, 5.1);
  EXPECT_EQ(r.cylinders.outer[3].axis_origin_bone, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(r.family, "test");
  EXPECT_EQ(r.build_seconds, 1.25);
}

TEST(CharacterCodec, RefusesInconsistentMessagesNamingTheField) {
  const aura::v1::CharacterAsset good = ToAssetProto(TinyModel());
  ASSERT_TRUE(FromAssetProto(good).ok());

  auto expect_error = [](aura::v1::CharacterAsset a, const std::string& field) {
    auto r = FromAssetProto(a);
    ASSERT_FALSE(r.ok()) << field;
    EXPECT_NE(r.status().message().find(field), std::string::npos) << r.status();
  };
  aura::v1::CharacterAsset a = good;
  a.mutable_aura()->set_tetrahedra(0, 99);
  expect_error(a, "aura.tetrahedra");
  a = good;
  a.mutable_skin()->mutable_positions_m()->RemoveLast();
  expect_error(a, "skin.positions_m");
  a = good;
  a.mutable_skeleton()->set_joint_names(3, "spine_one");
  expect_error(a, "skeleton");
  a = good;
  a.mutable_skin_weights()->set_weights(0, 0.5);
  expect_error(a, "skin_weights");
  a = good;
  a.set_schema_version(kCharacterSchemaVersion + 1);
  expect_error(a, "schema_version");
  a = good;
  a.mutable_parts()->RemoveLast();
  expect_error(a, "parts");
}

}  // namespace
}  // namespace aura
