# Every *_test.cc in this folder goes into one binary, so a new test file needs no edit here.
file(GLOB AURA_METRICS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
aura_test(metrics_test SOURCES ${AURA_METRICS_TESTS} DEPS aura_metrics)
