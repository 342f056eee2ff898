aura_test(asset_test SOURCES asset_file_test.cc DEPS aura_asset)
