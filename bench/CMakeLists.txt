aura_executable(aura-bench
  SOURCES aura_bench.cc
  DEPS aura_character aura_body aura_retarget aura_scene aura_metrics CLI11::CLI11 TBB::tbb nlohmann_json::nlohmann_json)
