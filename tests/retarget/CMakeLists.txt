aura_test(retarget_test SOURCES retarget_session_test.cc quality_threshold_test.cc
          penetration_guard_test.cc
          DEPS aura_retarget aura_scene NEEDS_CAST)
