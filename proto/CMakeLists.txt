# Protobuf schemas compiled into one library, aura_proto. The asset schema is plain Protobuf;
# the gRPC service protos add their generated stubs in a second library, aura_service_proto,
# so that only the server and clients link gRPC (the engine areas link aura_proto alone).
set(AURA_PROTOS ${CMAKE_CURRENT_SOURCE_DIR}/aura/v1/character_asset.proto)
set(AURA_PROTO_OUT ${CMAKE_CURRENT_BINARY_DIR})
set(AURA_PROTO_SRCS "")
foreach(proto ${AURA_PROTOS})
  get_filename_component(stem ${proto} NAME_WE)
  set(cc ${AURA_PROTO_OUT}/aura/v1/${stem}.pb.cc)
  set(h ${AURA_PROTO_OUT}/aura/v1/${stem}.pb.h)
  add_custom_command(
    OUTPUT ${cc} ${h}
    COMMAND protobuf::protoc --proto_path=${CMAKE_CURRENT_SOURCE_DIR} --cpp_out=${AURA_PROTO_OUT} ${proto}
    DEPENDS ${proto} protobuf::protoc
    COMMENT "protoc ${stem}.proto")
  list(APPEND AURA_PROTO_SRCS ${cc})
endforeach()
add_library(aura_proto STATIC ${AURA_PROTO_SRCS})
target_include_directories(aura_proto PUBLIC ${AURA_PROTO_OUT})
target_link_libraries(aura_proto PUBLIC protobuf::libprotobuf)

# gRPC services. Debian's gRPC ships pkg-config files but no CMake package, and no .pc for
# grpc++_reflection, which is found as a plain library next to grpc++. GLOBAL so server/,
# clients/ and tests/ see the imported targets.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GRPCPP REQUIRED IMPORTED_TARGET GLOBAL grpc++ grpc)
find_program(AURA_GRPC_CPP_PLUGIN grpc_cpp_plugin REQUIRED)
find_library(AURA_GRPCPP_REFLECTION grpc++_reflection REQUIRED HINTS ${GRPCPP_LIBRARY_DIRS})

set(AURA_SERVICE_PROTOS ${CMAKE_CURRENT_SOURCE_DIR}/aura/v1/retarget_service.proto)
set(AURA_SERVICE_SRCS "")
foreach(proto ${AURA_SERVICE_PROTOS})
  get_filename_component(stem ${proto} NAME_WE)
  set(out ${AURA_PROTO_OUT}/aura/v1/${stem})
  add_custom_command(
    OUTPUT ${out}.pb.cc ${out}.pb.h ${out}.grpc.pb.cc ${out}.grpc.pb.h
    COMMAND protobuf::protoc --proto_path=${CMAKE_CURRENT_SOURCE_DIR}
            --cpp_out=${AURA_PROTO_OUT} --grpc_out=${AURA_PROTO_OUT}
            --plugin=protoc-gen-grpc=${AURA_GRPC_CPP_PLUGIN} ${proto}
    DEPENDS ${proto} ${AURA_PROTOS} protobuf::protoc
    COMMENT "protoc + grpc_cpp_plugin ${stem}.proto")
  list(APPEND AURA_SERVICE_SRCS ${out}.pb.cc ${out}.grpc.pb.cc)
endforeach()
add_library(aura_service_proto STATIC ${AURA_SERVICE_SRCS})
target_include_directories(aura_service_proto PUBLIC ${AURA_PROTO_OUT})
target_link_libraries(aura_service_proto PUBLIC aura_proto PkgConfig::GRPCPP)
