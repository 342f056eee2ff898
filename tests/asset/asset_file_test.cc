#include "core/asset/asset_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace aura {
namespace {

class AssetFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("aura_asset_file_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }

  static std::string ReadAll(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }
  static void WriteAll(const std::string& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  }

  std::filesystem::path dir_;
};

TEST_F(AssetFileTest, RoundTripsThePayloadExactly) {
  std::string payload(100000, '\0');
  for (size_t i = 0; i < payload.size(); ++i) payload[i] = static_cast<char>(i * 7919 % 251);
  ASSERT_TRUE(WriteAssetPayload(Path("a.aura"), payload).ok());
  auto read = ReadAssetPayload(Path("a.aura"));
  ASSERT_TRUE(read.ok()) << read.status();
  EXPECT_EQ(*read, payload);
  EXPECT_FALSE(std::filesystem::exists(Path("a.aura.partial")));
}

TEST_F(AssetFileTest, RefusesAFlippedByteWithAChecksumError) {
  ASSERT_TRUE(WriteAssetPayload(Path("a.aura"), std::string(1000, 'x')).ok());
  std::string bytes = ReadAll(Path("a.aura"));
  bytes[500] ^= 0x01;
  WriteAll(Path("a.aura"), bytes);
  auto read = ReadAssetPayload(Path("a.aura"));
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.status().code(), absl::StatusCode::kDataLoss);
  EXPECT_NE(read.status().message().find("checksum"), std::string::npos);
}

TEST_F(AssetFileTest, RefusesTruncatedForeignAndNewerFiles) {
  ASSERT_TRUE(WriteAssetPayload(Path("a.aura"), std::string(1000, 'x')).ok());
  const std::string good = ReadAll(Path("a.aura"));

  WriteAll(Path("t.aura"), good.substr(0, good.size() - 10));
  EXPECT_NE(ReadAssetPayload(Path("t.aura")).status().message().find("truncated"),
            std::string::npos);

  WriteAll(Path("f.aura"), "glTF\x02\0\0\0 this is some other file format");
  EXPECT_NE(ReadAssetPayload(Path("f.aura")).status().message().find("not an Aura"),
            std::string::npos);

  std::string newer = good;
  newer[8] = 9;
  WriteAll(Path("n.aura"), newer);
  EXPECT_EQ(ReadAssetPayload(Path("n.aura")).status().code(),
            absl::StatusCode::kFailedPrecondition);

  EXPECT_EQ(ReadAssetPayload(Path("missing.aura")).status().code(), absl::StatusCode::kNotFound);
}

}  // namespace
}  // namespace aura
