aura_library(aura_character
  SOURCES character_codec.cc character_builder.cc character_summary.cc character_export.cc
          cast_builder.cc asset_directory.cc family_fit.cc
  DEPS aura_aura aura_body aura_asset aura_geometry TBB::tbb nlohmann_json::nlohmann_json absl::strings
       absl::str_format absl::status absl::statusor)
