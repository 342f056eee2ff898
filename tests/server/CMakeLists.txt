# Server tests: validation units, and an in-process server on 127.0.0.1:0 driven through the
# generated stubs with the echo engine (a test double that lives here only).
aura_test(aura_server_test
  SOURCES test_server.cc frame_validation_test.cc session_validation_test.cc
          pending_frames_test.cc server_protocol_test.cc server_limits_test.cc
          server_auth_test.cc server_tls_test.cc server_lifecycle_test.cc
          server_stats_test.cc request_parser_test.cc skeleton_plausibility_test.cc
  DEPS aura_server aura_client)

# The per-frame path of the production engine allocates nothing: its own binary, because the
# heap counter replaces the allocator of the whole process, and it reads the built cast.
aura_test(server_frame_allocation_test
  SOURCES frame_path_allocation_test.cc ${AURA_SOURCE_ROOT}/tests/common/heap_counter.cc
  DEPS aura_server aura_scene aura_test_scenes NEEDS_SCENES)
