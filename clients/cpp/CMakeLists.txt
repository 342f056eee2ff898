# aura_client: what every C++ client shares (channel and token, characters, BVH source motion,
# one driven stream, latency figures); aura-client is the command-line front end.
aura_library(aura_client
  SOURCES client_channel.cc characters.cc source_motion.cc pose_stream.cc latency_stats.cc
  DEPS aura_service_proto aura_motion aura_skeleton aura_percentile PkgConfig::GRPCPP absl::status absl::statusor
       absl::strings absl::str_format nlohmann_json::nlohmann_json)

aura_executable(aura-client
  SOURCES main.cc
  DEPS aura_client CLI11::CLI11 nlohmann_json::nlohmann_json)
