#include "core/io/gltf_import.h"

#include <gtest/gtest.h>

#include <fstream>

#include "absl/strings/match.h"
#include "core/geometry/mesh_topology.h"
#include "tests/io/test_character.h"

namespace aura {
namespace {

using testing::TestCharacterSpec;

ImportResult WriteAndImport(const std::string& file, const TestCharacterSpec& spec) {
  const std::string path = testing::TempDir("import") + "/" + file;
  const std::string err = testing::WriteTestCharacter(path, spec);
  if (!err.empty()) return ImportError(ImportFailure::kInvalidFile, path, err);
  return ImportGltfCharacter(path);
}

void ExpectTestBox(const ImportedCharacter& c) {
  const Body& b = c.body;
  EXPECT_EQ(b.name, "box");
  EXPECT_EQ(c.report.joint_table, "mixamo");
  EXPECT_EQ(c.report.joint_head_source, "inverse bind matrices");
  // 20 split glTF corners weld to 8; the 4-vertex top hole is fanned from 1 new vertex.
  EXPECT_EQ(c.report.source_vertices, 20);
  EXPECT_EQ(c.report.vertices_welded, 12);
  EXPECT_EQ(c.report.holes.holes_closed, 1);
  EXPECT_EQ(b.skin.V.rows(), 9);
  EXPECT_EQ(b.skin.F.rows(), 14);
  ASSERT_EQ(c.report.welded_of_source.size(), 20u);
  const MeshTopologyReport topo = AnalyzeTopology(b.skin);
  EXPECT_TRUE(topo.closed_manifold()) << topo.Describe();
  EXPECT_EQ(topo.euler_characteristic, 2);
  EXPECT_NEAR(c.report.volume_m3, 0.3 * 1.2 * 0.2, 1e-6);
  EXPECT_NEAR(b.mass_kg, 0.072 * 1010, 1e-3);
  EXPECT_NEAR(b.height_m, 1.2, 1e-6);
  EXPECT_NEAR(b.skin.V.col(0).maxCoeff(), 0.15, 1e-6);
  EXPECT_NEAR(b.skin.V.col(2).maxCoeff(), 0.1, 1e-6);
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_LT((b.skeleton.rest_positions.row(j).transpose() - testing::TestJointPosition(j)).norm(),
              1e-5)
        << kJointNames[j];
  }
  // Lower corners follow the pelvis; upper ones Spine + SpineTwist, folded into spine1.
  EXPECT_EQ(ValidateSkinWeights(b.weights, 1e-9), "");
  for (int v = 0; v < 8; ++v) {
    const int expected = b.skin.V(v, 1) > 0.6 ? kSpine1 : kPelvis;
    EXPECT_EQ(b.weights.joints(v, 0), expected) << v;
    EXPECT_DOUBLE_EQ(b.weights.weights(v, 0), 1.0) << v;
  }
  ASSERT_EQ(c.report.folded.size(), 1u);
  EXPECT_EQ(c.report.folded[0].rfind("mixamorig:SpineTwist -> spine1", 0), 0u)
      << c.report.folded[0];
}

TEST(GltfImport, SkinnedTwoBoneBoxWithHoleGlb) {
  const ImportResult r = WriteAndImport("box.glb", {});
  ASSERT_TRUE(r.ok()) << r.status().message();
  ExpectTestBox(r.value());
  EXPECT_TRUE(r->report.warnings.empty()) << r->report.Summary();
}

TEST(GltfImport, AsciiGltfCentimetresFacingMinusZ) {
  TestCharacterSpec spec;
  spec.binary = false;
  spec.root_scale = 0.01;    // stored in centimetres under a scaled root node
  spec.face_minus_z = true;  // turned around: must come back facing +Z
  const ImportResult r = WriteAndImport("box.gltf", spec);
  ASSERT_TRUE(r.ok()) << r.status().message();
  ExpectTestBox(r.value());
  ASSERT_EQ(r->report.warnings.size(), 1u) << r->report.Summary();
  EXPECT_NE(r->report.warnings[0].find("faced -Z"), std::string::npos);
}

TEST(GltfImport, LargeHoleIsRefusedWithCounts) {
  const std::string path = testing::TempDir("hole") + "/box.glb";
  ASSERT_EQ(testing::WriteTestCharacter(path, {}), "");
  ImportOptions options;
  options.max_hole_vertices = 3;
  const ImportResult r = ImportGltfCharacter(path, options);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(ImportFailureOf(r.status()), ImportFailure::kNotClosed);
  EXPECT_TRUE(absl::StartsWith(r.status().message(), path + ": "));
  EXPECT_NE(r.status().message().find("4 boundary edges"), std::string::npos)
      << r.status().message();
  EXPECT_NE(r.status().message().find("raise max_hole_vertices"), std::string::npos);
}

TEST(GltfImport, FileWithoutSkinIsRefused) {
  TestCharacterSpec spec;
  spec.skinned = false;
  const ImportResult r = WriteAndImport("unskinned.glb", spec);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(ImportFailureOf(r.status()), ImportFailure::kNoSkin);
  EXPECT_TRUE(absl::IsFailedPrecondition(r.status())) << r.status();
  EXPECT_NE(r.status().message().find("unskinned.glb: no skinned triangle mesh"), std::string::npos)
      << r.status().message();
}

TEST(GltfImport, MissingEmptyAndCorruptFilesGiveClearErrors) {
  const std::string dir = testing::TempDir("corrupt");
  const ImportResult missing = ImportGltfCharacter(dir + "/nope.glb");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(ImportFailureOf(missing.status()), ImportFailure::kNotFound);
  EXPECT_TRUE(absl::IsNotFound(missing.status())) << missing.status();

  std::ofstream(dir + "/empty.glb").close();
  const ImportResult empty = ImportGltfCharacter(dir + "/empty.glb");
  ASSERT_FALSE(empty.ok());
  EXPECT_EQ(ImportFailureOf(empty.status()), ImportFailure::kInvalidFile);
  EXPECT_TRUE(absl::IsInvalidArgument(empty.status())) << empty.status();
  EXPECT_NE(empty.status().message().find("not a readable glTF 2.0 file"), std::string::npos);

  // A valid .glb cut in half: the header promises more bytes than the file holds.
  const std::string good = dir + "/good.glb";
  ASSERT_EQ(testing::WriteTestCharacter(good, {}), "");
  std::ifstream in(good, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(dir + "/cut.glb", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  const ImportResult cut = ImportGltfCharacter(dir + "/cut.glb");
  ASSERT_FALSE(cut.ok());
  EXPECT_EQ(ImportFailureOf(cut.status()), ImportFailure::kInvalidFile) << cut.status().message();

  std::ofstream(dir + "/junk.gltf") << "{ this is not json";
  const ImportResult junk = ImportGltfCharacter(dir + "/junk.gltf");
  ASSERT_FALSE(junk.ok());
  EXPECT_EQ(ImportFailureOf(junk.status()), ImportFailure::kInvalidFile);
  EXPECT_TRUE(absl::StartsWith(junk.status().message(), dir + "/junk.gltf" + ": "));
}

TEST(GltfImport, UnmappableRigNamesTheMissingJoints) {
  const std::string path = testing::TempDir("unmapped") + "/box.glb";
  ASSERT_EQ(testing::WriteTestCharacter(path, {}), "");
  const absl::StatusOr<JointMap> table = ParseJointMap("mixamorig:Hips pelvis\n", "hips.map");
  ASSERT_TRUE(table.ok());
  ImportOptions options;
  options.joint_map = &table.value();
  const ImportResult r = ImportGltfCharacter(path, options);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(ImportFailureOf(r.status()), ImportFailure::kUnmappedRig);
  EXPECT_NE(r.status().message().find("box.glb: rig cannot be mapped with table 'hips.map'"),
            std::string::npos)
      << r.status().message();
}

}  // namespace
}  // namespace aura
