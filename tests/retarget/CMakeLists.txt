aura_test(retarget_test SOURCES retarget_session_test.cc DEPS aura_retarget NEEDS_CAST)
