#include "core/asset/asset_file.h"

#include <zlib.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "absl/strings/str_cat.h"

namespace aura {
namespace {

constexpr size_t kHeaderSize = 24;

void PutLittleEndian(uint64_t value, int bytes, char* out) {
  for (int i = 0; i < bytes; ++i) out[i] = static_cast<char>((value >> (8 * i)) & 0xff);
}

uint64_t GetLittleEndian(const char* in, int bytes) {
  uint64_t value = 0;
  for (int i = 0; i < bytes; ++i) value |= uint64_t{static_cast<unsigned char>(in[i])} << (8 * i);
  return value;
}

uint32_t Crc32(const std::string& bytes) {
  uLong crc = crc32(0L, Z_NULL, 0);
  // zlib takes uInt lengths; feed large payloads in chunks.
  size_t offset = 0;
  while (offset < bytes.size()) {
    const size_t chunk = std::min<size_t>(bytes.size() - offset, 1u << 30);
    crc = crc32(crc, reinterpret_cast<const Bytef*>(bytes.data() + offset),
                static_cast<uInt>(chunk));
    offset += chunk;
  }
  return static_cast<uint32_t>(crc);
}

}  // namespace

absl::Status WriteAssetPayload(const std::string& path, const std::string& payload) {
  char header[kHeaderSize];
  std::memcpy(header, kAssetMagic, 8);
  PutLittleEndian(kAssetFramingVersion, 4, header + 8);
  PutLittleEndian(Crc32(payload), 4, header + 12);
  PutLittleEndian(payload.size(), 8, header + 16);

  const std::string temp = path + ".partial";
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) return absl::UnavailableError(absl::StrCat("cannot write ", temp));
    out.write(header, kHeaderSize);
    out.write(payload.data(), static_cast<std::streamsize>(payload.size()));
    if (!out.flush()) return absl::UnavailableError(absl::StrCat("write failed: ", temp));
  }
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) return absl::UnavailableError(absl::StrCat("cannot rename ", temp, ": ", ec.message()));
  return absl::OkStatus();
}

absl::StatusOr<std::string> ReadAssetPayload(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrCat(path, ": cannot open"));
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < kHeaderSize || std::memcmp(bytes.data(), kAssetMagic, 8) != 0) {
    return absl::InvalidArgumentError(
        absl::StrCat(path, ": not an Aura character asset (missing AURAASET header)"));
  }
  const uint64_t version = GetLittleEndian(bytes.data() + 8, 4);
  if (version != kAssetFramingVersion) {
    return absl::FailedPreconditionError(absl::StrCat(path, ": asset framing version ", version,
                                                      ", this build reads version ",
                                                      kAssetFramingVersion, "; rebuild it"));
  }
  const uint64_t size = GetLittleEndian(bytes.data() + 16, 8);
  if (size != bytes.size() - kHeaderSize) {
    return absl::DataLossError(absl::StrCat(path, ": truncated or padded (header says ", size,
                                            " payload bytes, file has ",
                                            bytes.size() - kHeaderSize, ")"));
  }
  std::string payload = bytes.substr(kHeaderSize);
  const uint32_t expected = static_cast<uint32_t>(GetLittleEndian(bytes.data() + 12, 4));
  if (Crc32(payload) != expected) {
    return absl::DataLossError(absl::StrCat(path, ": checksum mismatch, the file is corrupt"));
  }
  return payload;
}

}  // namespace aura
