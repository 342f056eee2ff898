# Protobuf schemas compiled into one library, aura_proto. The asset schema is plain Protobuf;
# the gRPC service protos add their generated stubs here too.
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
