# Test scenes (core/scene): the script alone, and every scene authored on the built-in cast
# (average_man, average_woman) that the build_test_cast fixture builds.
aura_test(scene_test SOURCES scene_script_test.cc scene_author_test.cc
          DEPS aura_scene NEEDS_CAST)
