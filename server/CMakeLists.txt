# The streaming service: aura_server (library: validation, reactor, service, registry) and the
# aura-server program. gRPC and its reflection library, and OpenSSL (a TLS key pair is checked
# at start), are linked here only.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
aura_library(aura_server
  SOURCES retarget_engine.cc character_registry.cc character_registry_loading.cc builtin_cast.cc
          frame_validation.cc session_validation.cc skeleton_plausibility.cc pending_frames.cc
          server_stats.cc
          worker_pool.cc stream_registry.cc auth.cc proto_convert.cc request_parser.cc
          retarget_reactor.cc retargeter_service.cc server_lifecycle.cc aura_retarget_engine.cc
  DEPS aura_service_proto aura_retarget aura_percentile aura_character aura_body aura_asset aura_skeleton
       ${AURA_GRPCPP_REFLECTION} PkgConfig::GRPCPP TBB::tbb spdlog::spdlog absl::status
       absl::statusor absl::strings absl::str_format OpenSSL::Crypto)

aura_executable(aura-server
  SOURCES main.cc
  DEPS aura_server CLI11::CLI11)

# libFuzzer over request decoding and validation: clang only, opt-in.
option(AURA_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
if(AURA_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(WARNING "AURA_FUZZ needs clang (CMAKE_CXX_COMPILER=clang++); fuzzers not built")
  else()
    # The checked sources are compiled into the fuzzer itself, so they carry its coverage
    # instrumentation, and it links neither the asset codec nor the engine areas.
    aura_executable(frame_validation_fuzzer
      SOURCES fuzz/frame_validation_fuzzer.cc frame_validation.cc session_validation.cc
              skeleton_plausibility.cc ${AURA_SOURCE_ROOT}/core/motion/capture_layouts.cc
              pending_frames.cc retarget_engine.cc character_registry.cc
              ${AURA_SOURCE_ROOT}/core/retarget/session_options.cc
      DEPS aura_service_proto aura_skeleton absl::status absl::statusor absl::strings
           absl::str_format)
    target_compile_options(frame_validation_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(frame_validation_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
  endif()
endif()
