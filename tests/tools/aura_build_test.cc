// End-to-end tests of the aura-build program: the built-in cast (built by the suite's
// build_test_cast fixture with `aura-build cast --summary`), its JSON summary, inspect, export,
// and refusal of a corrupt asset.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include <nlohmann/json.hpp>

#include "core/character/character_codec.h"

namespace aura {
namespace {

namespace fs = std::filesystem;

struct CommandResult {
  int exit_code = -1;
  std::string out;  // stdout only; stderr goes to the test log
};

CommandResult RunProgram(const std::string& args) {
  CommandResult r;
  const std::string command = std::string(AURA_BUILD_PROGRAM) + " " + args;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

class AuraBuildCast : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(AURA_TEST_CAST_DIR);
    cast_ = new CommandResult;
    std::ifstream summary(*dir_ / "summary.json");
    if (summary) {
      cast_->exit_code = 0;
      cast_->out.assign(std::istreambuf_iterator<char>(summary), std::istreambuf_iterator<char>());
    }
  }
  static void TearDownTestSuite() {
    fs::remove(*dir_ / "corrupt.aura");
    fs::remove_all(*dir_ / "export");
    delete dir_;
    delete cast_;
  }
  static fs::path* dir_;
  static CommandResult* cast_;
};
fs::path* AuraBuildCast::dir_ = nullptr;
CommandResult* AuraBuildCast::cast_ = nullptr;

TEST_F(AuraBuildCast, BuildsSixCharactersAndTheTemplateWithASoundSummary) {
  ASSERT_EQ(cast_->exit_code, 0);
  const auto summary = nlohmann::json::parse(cast_->out);
  const auto& characters = summary.at("characters");
  ASSERT_GE(characters.size(), 7u);  // the template and at least six cast members
  for (const auto& c : characters) {
    const std::string name = c.at("name");
    SCOPED_TRACE(name);
    EXPECT_TRUE(fs::exists(*dir_ / (name + ".aura")));
    EXPECT_TRUE(c.at("watertight").get<bool>());
    EXPECT_GT(c.at("min_signed_tet_volume_m3").get<double>(), 0);
    EXPECT_GE(c.at("skin_vertices").get<int>(), 6000);
    EXPECT_LE(c.at("skin_vertices").get<int>(), 8000);
    EXPECT_EQ(c.at("skin_vertices"), characters[0].at("skin_vertices"));
    EXPECT_EQ(c.at("aura_tetrahedra"), characters[0].at("aura_tetrahedra"));
    EXPECT_GT(c.at("height_m").get<double>(), 1.4);
    EXPECT_GT(c.at("mass_kg").get<double>(), 35);
    EXPECT_GE(c.at("build_seconds").get<double>(), 0);
  }
}

TEST_F(AuraBuildCast, InspectPrintsTheSameSummaryAsTheBuild) {
  ASSERT_EQ(cast_->exit_code, 0);
  const auto summary = nlohmann::json::parse(cast_->out);
  const auto& first = summary.at("characters").at(1);
  const CommandResult r =
      RunProgram("inspect " + (*dir_ / (first.at("name").get<std::string>() + ".aura")).string() +
          " --json");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_EQ(nlohmann::json::parse(r.out), first);
}

TEST_F(AuraBuildCast, ExportWritesObjNodeEleAndSkeletonJson) {
  ASSERT_EQ(cast_->exit_code, 0);
  const auto summary = nlohmann::json::parse(cast_->out);
  const auto& c = summary.at("characters").at(1);
  const std::string name = c.at("name");
  fs::create_directories(*dir_ / "export");
  const std::string prefix = (*dir_ / "export" / name).string();
  const CommandResult r = RunProgram("export " + (*dir_ / (name + ".aura")).string() + " --out " + prefix);
  ASSERT_EQ(r.exit_code, 0);

  std::ifstream node(prefix + ".aura.node");
  int count = 0, dim = 0;
  node >> count >> dim;
  EXPECT_EQ(count, c.at("aura_vertices").get<int>());
  EXPECT_EQ(dim, 3);
  std::ifstream ele(prefix + ".aura.ele");
  ele >> count;
  EXPECT_EQ(count, c.at("aura_tetrahedra").get<int>());

  std::ifstream obj(prefix + ".skin.obj");
  int vertices = 0, faces = 0;
  for (std::string line; std::getline(obj, line);) {
    vertices += line.rfind("v ", 0) == 0;
    faces += line.rfind("f ", 0) == 0;
  }
  EXPECT_EQ(vertices, c.at("skin_vertices").get<int>());
  EXPECT_EQ(faces, c.at("skin_triangles").get<int>());

  const auto skeleton = nlohmann::json::parse(std::ifstream(prefix + ".skeleton.json"));
  EXPECT_EQ(skeleton.at("joints").size(), 52u);
  EXPECT_EQ(skeleton.at("joints")[20].at("name"), "left_wrist");
}

TEST_F(AuraBuildCast, RefusesACorruptAssetWithAClearMessage) {
  ASSERT_EQ(cast_->exit_code, 0);
  const auto summary = nlohmann::json::parse(cast_->out);
  const fs::path good = *dir_ / (summary.at("characters").at(1).at("name").get<std::string>() + ".aura");
  const fs::path bad = *dir_ / "corrupt.aura";
  fs::copy_file(good, bad, fs::copy_options::overwrite_existing);
  {
    std::fstream f(bad, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(1000);
    f.put('\x5a');
  }
  auto loaded = LoadCharacterModel(bad.string());
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.status().message().find("checksum"), std::string::npos) << loaded.status();
  EXPECT_NE(RunProgram("inspect " + bad.string()).exit_code, 0);
}

TEST(AuraBuild, UnknownSubcommandAndMissingArgumentsFail) {
  EXPECT_NE(RunProgram("frobnicate 2>/dev/null").exit_code, 0);
  EXPECT_NE(RunProgram("cast 2>/dev/null").exit_code, 0);
  EXPECT_NE(RunProgram("inspect /nonexistent.aura 2>/dev/null").exit_code, 0);
}

}  // namespace
}  // namespace aura
