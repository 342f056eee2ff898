# AURA_DEV_SKIP_MISSING_SOURCES (developer builds only, off by default): drop listed sources
# that do not exist yet, so one area being written does not stop everyone else configuring.
option(AURA_DEV_SKIP_MISSING_SOURCES "Skip missing source files (development only)" OFF)
function(aura_existing_sources out)
  set(kept "")
  foreach(src ${ARGN})
    if(NOT AURA_DEV_SKIP_MISSING_SOURCES OR IS_ABSOLUTE "${src}" OR EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${src}")
      list(APPEND kept ${src})
    else()
      message(WARNING "skipping missing source ${CMAKE_CURRENT_SOURCE_DIR}/${src}")
    endif()
  endforeach()
  set(${out} ${kept} PARENT_SCOPE)
endfunction()

# aura_library(NAME SOURCES ... DEPS ...): one static library per engine area, with our
# warning flags (errors) and the repository root on the include path.
function(aura_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  aura_existing_sources(ARG_SOURCES ${ARG_SOURCES})
  if(NOT ARG_SOURCES)
    return()
  endif()
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${AURA_SOURCE_ROOT})
  target_link_libraries(${name} PUBLIC ${ARG_DEPS})
  aura_warnings(${name})
endfunction()

function(aura_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror $<$<CXX_COMPILER_ID:GNU>:-Wno-error=maybe-uninitialized>)
endfunction()

# aura_executable(NAME SOURCES ... DEPS ...): a program in build/bin.
function(aura_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${AURA_SOURCE_ROOT})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  aura_warnings(${name})
endfunction()

# aura_test(NAME SOURCES ... DEPS ... [NEEDS_CAST]): a GoogleTest binary whose cases ctest
# registers one by one, as NAME.Suite.Case (gtest_discover_tests lists them after the build),
# so a case that calls GTEST_SKIP shows as skipped and a failing case is named. Each case runs
# in its own process: a per-process fixture that costs seconds belongs in the build tree (a
# ctest fixture that builds it once, as build_test_cast does for the cast).
# NEEDS_CAST: its tests read the built-in cast that the
# `build_test_cast` fixture builds once per suite run into AURA_TEST_CAST_DIR.
# NEEDS_SCENES: its tests read the authored test scenes (tests/scene/test_scenes.h) that the
# `author_test_scene_*` fixtures write once per suite run into AURA_TEST_SCENE_DIR (implies
# the cast, which they are authored on).
function(aura_test name)
  cmake_parse_arguments(ARG "NEEDS_CAST;NEEDS_SCENES" "" "SOURCES;DEPS" ${ARGN})
  aura_existing_sources(ARG_SOURCES ${ARG_SOURCES})
  if(NOT ARG_SOURCES)
    return()
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${AURA_SOURCE_ROOT})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE AURA_SHARED_DIR="${AURA_SOURCE_ROOT}/../shared"
                                               AURA_TEST_CAST_DIR="${AURA_TEST_CAST_DIR}")
  aura_warnings(${name})
  math(EXPR timeout "900 * ${AURA_TEST_TIMEOUT_SCALE}")
  set(properties TIMEOUT ${timeout})
  if(ARG_NEEDS_SCENES)
    list(APPEND properties FIXTURES_REQUIRED test_scenes ENVIRONMENT
         AURA_TEST_SCENE_DIR=${AURA_TEST_SCENE_DIR})
  elseif(ARG_NEEDS_CAST)
    list(APPEND properties FIXTURES_REQUIRED test_cast)
  endif()
  # CMake's discovery marks a case skipped when its output has gtest's "[  SKIPPED ]" line.
  math(EXPR discovery_timeout "30 * ${AURA_TEST_TIMEOUT_SCALE}")
  gtest_discover_tests(${name} TEST_PREFIX "${name}." EXTRA_ARGS --gtest_color=no NO_PRETTY_VALUES
                       DISCOVERY_TIMEOUT ${discovery_timeout} PROPERTIES ${properties})
endfunction()
