# Every *_test.cc in this folder goes into one binary, so a new test file needs no edit here.
file(GLOB AURA_GEOMETRY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
aura_test(geometry_test SOURCES ${AURA_GEOMETRY_TESTS} ${AURA_SOURCE_ROOT}/tests/common/heap_counter.cc
          DEPS aura_geometry)
