# The built-in cast, built once per suite run by the real program; tests declared NEEDS_CAST
# load it from here instead of rebuilding it.
set(AURA_TEST_CAST_DIR ${CMAKE_BINARY_DIR}/test-cast)
add_test(NAME build_test_cast
         COMMAND aura-build cast --out ${AURA_TEST_CAST_DIR} --summary ${AURA_TEST_CAST_DIR}/summary.json)
math(EXPR cast_timeout "900 * ${AURA_TEST_TIMEOUT_SCALE}")
set_tests_properties(build_test_cast PROPERTIES FIXTURES_SETUP test_cast TIMEOUT ${cast_timeout})
# The authored test scenes, likewise (tests/scene/test_scenes.h; the fixtures are there).
set(AURA_TEST_SCENE_DIR ${CMAKE_BINARY_DIR}/test-scenes)

add_subdirectory(skeleton)
add_subdirectory(skinning)
add_subdirectory(geometry)
add_subdirectory(body)
add_subdirectory(aura)
add_subdirectory(asset)
add_subdirectory(io)
add_subdirectory(character)
add_subdirectory(collision)
add_subdirectory(ik)
add_subdirectory(tools)
add_subdirectory(motion)
add_subdirectory(metrics)
add_subdirectory(render)
add_subdirectory(server)
add_subdirectory(scene)
add_subdirectory(retarget)
add_subdirectory(clients)
