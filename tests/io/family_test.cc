#include "core/io/family.h"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "absl/strings/match.h"
#include "core/geometry/mesh_topology.h"
#include "tests/io/test_character.h"

namespace aura {
namespace {

const std::string kCharacters = std::string(AURA_SHARED_DIR) + "/data/characters";
const char* kFiles[4] = {"mh_male_average", "mh_female_average", "mh_male_tall", "mh_male_heavy"};
const double kHeights[4] = {1.748, 1.605, 1.965, 1.748};  // README table
const double kVolumesL[4] = {65.3, 49.6, 86.2, 71.5};

std::vector<std::string> MakeHumanPaths() {
  std::vector<std::string> paths;
  for (const char* f : kFiles) paths.push_back(kCharacters + "/" + f + ".glb");
  return paths;
}

TEST(GltfFamily, ImportsTheFourMakeHumanCharacters) {
  if (!std::filesystem::exists(kCharacters + "/mh_male_average.glb")) {
    GTEST_SKIP() << "no shared characters at " << kCharacters;
  }
  const auto start = std::chrono::steady_clock::now();
  const absl::StatusOr<FamilyImport> family = ImportGltfFamily(MakeHumanPaths());
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(family.ok()) << family.status().message();
  ASSERT_EQ(family->bodies.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    const Body& b = family->bodies[i];
    const ImportReport& r = family->reports[i];
    SCOPED_TRACE(b.name);
    std::printf("%s\n  %.3f m, %.2f kg, %d skin vertices, %d triangles\n", r.Summary().c_str(),
                b.height_m, b.mass_kg, static_cast<int>(b.skin.V.rows()),
                static_cast<int>(b.skin.F.rows()));
    EXPECT_EQ(b.name, kFiles[i]);
    EXPECT_EQ(r.joint_table, "makehuman");
    EXPECT_EQ(r.joint_head_source, "head_m extras");
    EXPECT_EQ(b.skin.V.rows(), 13380);
    EXPECT_EQ(b.skin.F.rows(), 26756);
    EXPECT_EQ(r.holes.holes_closed, 0);
    EXPECT_TRUE(r.warnings.empty()) << r.Summary();
    const MeshTopologyReport topo = AnalyzeTopology(b.skin);
    EXPECT_TRUE(topo.closed_manifold()) << topo.Describe();
    EXPECT_EQ(topo.euler_characteristic, 2);
    EXPECT_NEAR(b.height_m, kHeights[i], 0.01);
    EXPECT_NEAR(r.volume_m3 * 1000, kVolumesL[i], 0.1);
    EXPECT_NEAR(b.mass_kg, r.volume_m3 * 1010, 1e-9);
    EXPECT_EQ(ValidateSkinWeights(b.weights, 1e-9), "");
    // Sensible skeleton: left at +x, ordered up the body, feet near the floor.
    const JointPositions& J = b.skeleton.rest_positions;
    EXPECT_GT(J(kLeftWrist, 0), 0.3);
    EXPECT_LT(J(kRightWrist, 0), -0.3);
    EXPECT_NEAR(J(kLeftWrist, 0), -J(kRightWrist, 0), 1e-6);
    EXPECT_GT(J(kHead, 1), J(kNeck, 1));
    EXPECT_GT(J(kNeck, 1), J(kSpine3, 1));
    EXPECT_GT(J(kSpine3, 1), J(kSpine2, 1));
    EXPECT_GT(J(kSpine2, 1), J(kSpine1, 1));
    EXPECT_GT(J(kSpine1, 1), J(kPelvis, 1));
    EXPECT_GT(J(kPelvis, 1), J(kLeftKnee, 1));
    EXPECT_GT(J(kLeftKnee, 1), J(kLeftAnkle, 1));
    EXPECT_LT(J(kLeftAnkle, 1), 0.12);
    EXPECT_LT(J(kLeftFoot, 1), 0.06);
    EXPECT_GT(J(kLeftFoot, 2), J(kLeftAnkle, 2) + 0.08);  // ball of the foot is forward
    EXPECT_GT(J(kLeftShoulder, 0), J(kLeftCollar, 0));
    EXPECT_GT(J(kLeftIndex1, 0), J(kLeftWrist, 0));
    // Folding kept the face on the head and the toes on the feet.
    for (int v = 0; v < b.skin.V.rows(); ++v) {
      if (b.skin.V(v, 1) > J(kHead, 1) + 0.05) {
        ASSERT_EQ(b.weights.DominantJoint(v), kHead) << "vertex " << v;
      }
    }
  }
  EXPECT_GT(family->bodies[3].mass_kg, family->bodies[0].mass_kg);
  std::printf("family import: %.3f s for 4 files\n", seconds);
}

// Writes `from` to `to` with triangle 0's first two indices swapped (same vertex count).
void WriteWithAlteredTriangles(const std::string& from, const std::string& to) {
  tinygltf::Model model;
  tinygltf::TinyGLTF io;
  std::string err, warn;
  ASSERT_TRUE(io.LoadBinaryFromFile(&model, &err, &warn, from)) << err;
  const tinygltf::Accessor& a = model.accessors[model.meshes[0].primitives[0].indices];
  ASSERT_EQ(a.componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  const tinygltf::BufferView& view = model.bufferViews[a.bufferView];
  unsigned char* p = model.buffers[view.buffer].data.data() + view.byteOffset + a.byteOffset;
  // Rotate triangle 0 and triangle 1 into each other's place: still closed and manifold,
  // but the triangle list is no longer the template's.
  for (int k = 0; k < 6; ++k) std::swap(p[k], p[6 + k]);
  ASSERT_TRUE(io.WriteGltfSceneToFile(&model, to, true, true, false, true));
}

TEST(GltfFamily, RefusesAMemberWithDifferentTriangles) {
  if (!std::filesystem::exists(kCharacters + "/mh_male_average.glb")) {
    GTEST_SKIP() << "no shared characters at " << kCharacters;
  }
  const std::string altered = testing::TempDir("family") + "/mh_altered.glb";
  WriteWithAlteredTriangles(kCharacters + "/mh_male_tall.glb", altered);
  const absl::StatusOr<FamilyImport> family =
      ImportGltfFamily({kCharacters + "/mh_male_average.glb", altered});
  ASSERT_FALSE(family.ok());
  EXPECT_EQ(ImportFailureOf(family.status()), ImportFailure::kTopologyMismatch);
  EXPECT_TRUE(absl::StartsWith(family.status().message(), altered + ": "));
  EXPECT_NE(family.status().message().find("2 triangles differ from the template's, first "
                                           "triangle 0"),
            std::string::npos)
      << family.status().message();
}

TEST(GltfFamily, RefusesAMemberWithDifferentVertexCount) {
  const std::string dir = testing::TempDir("family_small");
  testing::TestCharacterSpec open, closed;
  closed.open_top = false;
  ASSERT_EQ(testing::WriteTestCharacter(dir + "/open.glb", open), "");
  ASSERT_EQ(testing::WriteTestCharacter(dir + "/closed.glb", closed), "");
  // Open box: 8 welded + 1 hole vertex; closed box: 8.
  const absl::StatusOr<FamilyImport> family =
      ImportGltfFamily({dir + "/open.glb", dir + "/closed.glb"});
  ASSERT_FALSE(family.ok());
  EXPECT_EQ(family.status().message(),
            dir + "/closed.glb: skin topology differs from the family template " + dir +
                "/open.glb: 8 skin vertices after welding, the template has 9; all members "
                "must be exported from one base mesh");
  EXPECT_FALSE(ImportGltfFamily({}).ok());
  const absl::StatusOr<FamilyImport> same =
      ImportGltfFamily({dir + "/open.glb", dir + "/open.glb"});
  EXPECT_TRUE(same.ok());
}

}  // namespace
}  // namespace aura
