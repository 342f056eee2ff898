# aura_library(NAME SOURCES ... DEPS ...): one static library per engine area, with our
# warning flags (errors) and the repository root on the include path.
function(aura_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${AURA_SOURCE_ROOT})
  target_link_libraries(${name} PUBLIC ${ARG_DEPS})
  aura_warnings(${name})
endfunction()

function(aura_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror -Wno-error=maybe-uninitialized)
endfunction()

# aura_executable(NAME SOURCES ... DEPS ...): a program in build/bin.
function(aura_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${AURA_SOURCE_ROOT})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  aura_warnings(${name})
endfunction()

# aura_test(NAME SOURCES ... DEPS ...): a GoogleTest binary registered with ctest, one ctest
# entry per test case.
function(aura_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${AURA_SOURCE_ROOT})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE AURA_SHARED_DIR="${AURA_SOURCE_ROOT}/../shared")
  aura_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()
