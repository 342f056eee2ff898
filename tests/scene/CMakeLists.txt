# Test scenes (core/scene): the script alone, and every scene authored on the built-in cast
# (average_man, average_woman) that the build_test_cast fixture builds.
#
# The authored scenes are shared with other test binaries (aura_test_scenes): one fixture per
# kind authors it into AURA_TEST_SCENE_DIR once per suite run (tens of seconds each, run in
# parallel), and every NEEDS_SCENES case loads it from there.
add_library(aura_test_scenes STATIC test_scenes.cc)
target_include_directories(aura_test_scenes PUBLIC ${AURA_SOURCE_ROOT})
target_link_libraries(aura_test_scenes PUBLIC aura_scene aura_character GTest::gtest
                      nlohmann_json::nlohmann_json)
target_compile_definitions(aura_test_scenes PRIVATE AURA_TEST_CAST_DIR="${AURA_TEST_CAST_DIR}")
aura_warnings(aura_test_scenes)

aura_executable(author_test_scenes SOURCES author_test_scenes.cc DEPS aura_test_scenes)
math(EXPR scene_timeout "600 * ${AURA_TEST_TIMEOUT_SCALE}")
foreach(kind shoulder-rub hug handshake punch)
  add_test(NAME author_test_scene_${kind}
           COMMAND author_test_scenes ${AURA_TEST_SCENE_DIR} ${kind})
  set_tests_properties(author_test_scene_${kind} PROPERTIES
    FIXTURES_SETUP test_scenes FIXTURES_REQUIRED test_cast TIMEOUT ${scene_timeout})
endforeach()

aura_test(scene_test SOURCES scene_script_test.cc scene_author_test.cc
          DEPS aura_scene aura_test_scenes NEEDS_SCENES)
