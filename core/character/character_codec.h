// Conversion between CharacterModel and its Protobuf schema (aura.v1.CharacterAsset), and the
// asset files that hold it (asset_file.h gives the framing).
#pragma once

#include <string>

#include "absl/status/statusor.h"
#include "aura/v1/character_asset.pb.h"
#include "core/character/character_model.h"

namespace aura {

// Schema version written into CharacterAsset.schema_version; bump on incompatible change.
inline constexpr uint32_t kCharacterSchemaVersion = 1;

aura::v1::CharacterAsset ToAssetProto(const CharacterModel& model);

// Validates sizes, index ranges and the schema version; errors name the field at fault.
absl::StatusOr<CharacterModel> FromAssetProto(const aura::v1::CharacterAsset& asset);

absl::Status SaveCharacterModel(const CharacterModel& model, const std::string& path);
absl::StatusOr<CharacterModelPtr> LoadCharacterModel(const std::string& path);

}  // namespace aura
