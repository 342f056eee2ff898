# aura-bench: the whole-frame and offline-build figures the project quotes (JSON).
aura_executable(aura-bench
  SOURCES aura_bench.cc
  DEPS aura_character aura_body aura_retarget aura_scene aura_metrics CLI11::CLI11 TBB::tbb nlohmann_json::nlohmann_json)

# aura-micro-bench: Google Benchmark micro-benchmarks of the per-frame kernels (skinning, point
# location, the IK solve) and of one body; not part of ctest. The IK ones use the IK tests'
# small character; the rest read the cast that the test suite builds (or --assets DIR).
aura_executable(aura-micro-bench
  SOURCES micro_bench.cc ${AURA_SOURCE_ROOT}/tests/ik/test_character.cc
  DEPS aura_retarget aura_body aura_character aura_ik benchmark::benchmark)
target_compile_definitions(aura-micro-bench PRIVATE
  AURA_DEFAULT_CAST_DIR="${CMAKE_BINARY_DIR}/test-cast")
