aura_executable(aura-build
  SOURCES aura_build/main.cc aura_build/commands.cc
  DEPS aura_character aura_body aura_io CLI11::CLI11 TBB::tbb nlohmann_json::nlohmann_json)
aura_executable(aura-preview SOURCES body_preview/main.cc DEPS aura_body aura_render CLI11::CLI11)
aura_executable(aura-retarget
  SOURCES aura_retarget/main.cc
  DEPS aura_retarget CLI11::CLI11 TBB::tbb)
aura_executable(aura-scene SOURCES aura_scene/main.cc DEPS aura_scene CLI11::CLI11 nlohmann_json::nlohmann_json)
