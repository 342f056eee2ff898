# Every *_test.cc in this folder goes into io_test (aura_motion for the test that one joint
# map serves skins and clips alike); test_character.cc writes the tiny glTF
# characters the tests import.
file(GLOB AURA_IO_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
aura_test(io_test SOURCES ${AURA_IO_TESTS} test_character.cc DEPS aura_io aura_motion)
