aura_test(tools_test SOURCES aura_build_test.cc DEPS aura_character nlohmann_json::nlohmann_json
          NEEDS_CAST)
target_compile_definitions(tools_test PRIVATE AURA_BUILD_PROGRAM="$<TARGET_FILE:aura-build>")
add_dependencies(tools_test aura-build)
