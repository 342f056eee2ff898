aura_executable(aura-load
  SOURCES main.cc load_run.cc load_report.cc scene_source.cc
  DEPS aura_client CLI11::CLI11 nlohmann_json::nlohmann_json)
