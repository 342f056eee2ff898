// The on-disk framing of a character asset: a fixed header, then the serialized
// aura.v1.CharacterAsset Protobuf message (proto/aura/v1/character_asset.proto).
//
//   offset  size  field
//        0     8  magic "AURAASET"
//        8     4  framing version (little endian), currently 1
//       12     4  CRC-32 (zlib) of the payload
//       16     8  payload length in bytes (little endian)
//       24     n  payload: CharacterAsset bytes
//
// Another language reads it by skipping 24 bytes and parsing the message. Reading refuses a
// file that is not an asset, is from a newer framing version, is truncated, or fails its CRC.
#pragma once

#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace aura {

inline constexpr char kAssetMagic[8] = {'A', 'U', 'R', 'A', 'A', 'S', 'E', 'T'};
inline constexpr uint32_t kAssetFramingVersion = 1;
inline constexpr const char* kAssetExtension = ".aura";

// Writes payload atomically (a temporary file in the same directory, then rename), so a reader
// never sees a half-written asset.
absl::Status WriteAssetPayload(const std::string& path, const std::string& payload);

// Returns the verified payload, or an error naming the file and what is wrong with it.
absl::StatusOr<std::string> ReadAssetPayload(const std::string& path);

}  // namespace aura
