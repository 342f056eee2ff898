aura_test(retarget_test SOURCES retarget_session_test.cc quality_threshold_test.cc
          ${AURA_SOURCE_ROOT}/tests/common/heap_counter.cc
          penetration_guard_test.cc frame_allocation_test.cc
          DEPS aura_retarget aura_scene aura_test_scenes NEEDS_SCENES)
