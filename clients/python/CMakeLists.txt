# Python stubs for clients/python/aura_client, generated into this build directory (never
# committed). Debian's grpc_tools (python3-grpc-tools 1.14) bundles a protoc too old for
# proto3 `optional`, so the system protoc (the one that builds the C++ stubs, matching
# python3-protobuf 3.21) writes the messages and Debian's grpc_python_plugin the service.
find_program(AURA_GRPC_PYTHON_PLUGIN grpc_python_plugin)
set(AURA_PY_STUBS_DIR ${CMAKE_CURRENT_BINARY_DIR}/gen CACHE INTERNAL "generated Python stubs")
if(NOT AURA_GRPC_PYTHON_PLUGIN)
  message(WARNING "grpc_python_plugin not found (protobuf-compiler-grpc): no Python stubs")
  return()
endif()
set(proto_dir ${AURA_SOURCE_ROOT}/proto)
set(protos ${proto_dir}/aura/v1/character_asset.proto ${proto_dir}/aura/v1/retarget_service.proto)
set(outputs ${AURA_PY_STUBS_DIR}/aura/v1/character_asset_pb2.py
            ${AURA_PY_STUBS_DIR}/aura/v1/retarget_service_pb2.py
            ${AURA_PY_STUBS_DIR}/aura/v1/retarget_service_pb2_grpc.py)
add_custom_command(
  OUTPUT ${outputs}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${AURA_PY_STUBS_DIR}
  COMMAND protobuf::protoc --proto_path=${proto_dir} --python_out=${AURA_PY_STUBS_DIR}
          --grpc_python_out=${AURA_PY_STUBS_DIR}
          --plugin=protoc-gen-grpc_python=${AURA_GRPC_PYTHON_PLUGIN} ${protos}
  DEPENDS ${protos} protobuf::protoc
  COMMENT "protoc + grpc_python_plugin: Python stubs for aura_client")
add_custom_target(aura_python_stubs ALL DEPENDS ${outputs})
