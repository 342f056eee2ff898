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

# aura_test(NAME SOURCES ... DEPS ... [NEEDS_CAST]): a GoogleTest binary registered with ctest.
# NEEDS_CAST: its tests read the built-in cast that the
# `build_test_cast` fixture builds once per suite run into AURA_TEST_CAST_DIR.
function(aura_test name)
  cmake_parse_arguments(ARG "NEEDS_CAST" "" "SOURCES;DEPS" ${ARGN})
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
  # One ctest entry per binary, not per test case: several binaries share an expensive
  # per-process fixture (the body model, a template aura), which must be built once, not once
  # per case.
  add_test(NAME ${name} COMMAND ${name} --gtest_color=no)
  math(EXPR timeout "900 * ${AURA_TEST_TIMEOUT_SCALE}")
  set_tests_properties(${name} PROPERTIES TIMEOUT ${timeout})
  if(ARG_NEEDS_CAST)
    set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED test_cast)
  endif()
endfunction()
