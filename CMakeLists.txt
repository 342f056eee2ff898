cmake_minimum_required(VERSION 3.25)
project(aura VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(AURA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(AURA_BUILD_TESTS "Build the GoogleTest suite" ON)
option(AURA_BUILD_BENCH "Build the benchmarks" ON)

# Per-test time limits scale with the build: the sanitizers run the engine several times slower.
set(AURA_TEST_TIMEOUT_SCALE 1)
if(AURA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  set(AURA_TEST_TIMEOUT_SCALE 6)
endif()

# Eigen is configured alike in every target: a definition that changes Eigen's inline code
# (EIGEN_RUNTIME_NO_MALLOC, EIGEN_* in general) on one target but not another would compile
# one function two ways. The allocation-free tests count heap allocations instead
# (tests/common/heap_counter.h), which works in Release too.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Protobuf REQUIRED)
find_package(TBB REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(absl REQUIRED)
find_package(Ceres REQUIRED)

include(cmake/AuraTarget.cmake)

# Our own targets include from the repository root: #include "core/skeleton/skeleton.h".
set(AURA_SOURCE_ROOT ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(proto)
add_subdirectory(core)
add_subdirectory(tools)
add_subdirectory(server)
add_subdirectory(clients)
if(AURA_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(AURA_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)

  add_subdirectory(tests)
endif()
