find_package(ZLIB REQUIRED)
aura_library(aura_asset
  SOURCES asset_file.cc
  DEPS aura_proto absl::status absl::statusor absl::strings ZLIB::ZLIB)
