# Every *_test.cc in this folder goes into collision_test; test_characters.cc builds the tiny
# hand-made characters they share; the heap counter serves the allocation test.
file(GLOB AURA_COLLISION_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
aura_test(collision_test SOURCES ${AURA_COLLISION_TESTS} test_characters.cc
          ${AURA_SOURCE_ROOT}/tests/common/heap_counter.cc
          DEPS aura_collision aura_character NEEDS_CAST)
