# End-to-end tests of the clients: real aura-server processes on loopback (port 0, read back
# from the log) serving the suite's built cast, driven by the real aura-client, aura-load and
# the Python package, compared with aura-retarget.
set(AURA_CLIENTS_TEST_WORK_DIR ${CMAKE_CURRENT_BINARY_DIR}/work)
aura_test(aura_clients_e2e_test
  SOURCES process.cc stream_e2e_test.cc lifecycle_e2e_test.cc
          ${AURA_SOURCE_ROOT}/clients/load/scene_source.cc
  DEPS aura_client aura_motion nlohmann_json::nlohmann_json
  NEEDS_CAST)
if(TARGET aura_clients_e2e_test)
  target_compile_definitions(aura_clients_e2e_test PRIVATE
    AURA_SERVER_BIN="$<TARGET_FILE:aura-server>" AURA_CLIENT_BIN="$<TARGET_FILE:aura-client>"
    AURA_LOAD_BIN="$<TARGET_FILE:aura-load>" AURA_RETARGET_BIN="$<TARGET_FILE:aura-retarget>"
    AURA_SCENE_BIN="$<TARGET_FILE:aura-scene>"
    AURA_CLIENTS_TEST_WORK_DIR="${AURA_CLIENTS_TEST_WORK_DIR}")
  # The programs under test are built with the test, so `--target aura_clients_e2e_test` is
  # enough to run it.
  add_dependencies(aura_clients_e2e_test aura-server aura-client aura-load aura-retarget aura-scene)
endif()

# The Python client needs the generated stubs and Debian's grpc for /usr/bin/python3; without
# either the test is still registered, and reports itself skipped saying what is missing.
set(python_client_missing "")
if(NOT TARGET aura_python_stubs)
  set(python_client_missing "the Python stubs (grpc_python_plugin, Debian's protobuf-compiler-grpc)")
else()
  execute_process(COMMAND /usr/bin/python3 -c "import grpc" RESULT_VARIABLE python_grpc_rc
                  OUTPUT_QUIET ERROR_QUIET)
  if(NOT python_grpc_rc EQUAL 0)
    set(python_client_missing "grpc for /usr/bin/python3 (Debian's python3-grpcio)")
  endif()
endif()
if(python_client_missing STREQUAL "")
  add_test(NAME python_client_matches_cpp_client
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python_client_test.py
                   --server $<TARGET_FILE:aura-server> --client $<TARGET_FILE:aura-client>
                   --scene-tool $<TARGET_FILE:aura-scene> --cast ${AURA_TEST_CAST_DIR}
                   --work ${AURA_CLIENTS_TEST_WORK_DIR})
  math(EXPR python_timeout "600 * ${AURA_TEST_TIMEOUT_SCALE}")
  set_tests_properties(python_client_matches_cpp_client PROPERTIES
    ENVIRONMENT "PYTHONPATH=${AURA_SOURCE_ROOT}/clients/python;AURA_PY_STUBS=${AURA_PY_STUBS_DIR};AURA_TEST_TIMEOUT_SCALE=${AURA_TEST_TIMEOUT_SCALE}"
    FIXTURES_REQUIRED test_cast TIMEOUT ${python_timeout})
else()
  message(STATUS "python_client_matches_cpp_client will be skipped: no ${python_client_missing}")
  add_test(NAME python_client_matches_cpp_client
           COMMAND ${CMAKE_COMMAND} -E echo
                   "SKIPPED: python_client_matches_cpp_client needs ${python_client_missing}")
  set_tests_properties(python_client_matches_cpp_client PROPERTIES
    SKIP_REGULAR_EXPRESSION "SKIPPED: python_client_matches_cpp_client")
endif()
