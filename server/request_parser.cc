#include "server/request_parser.h"

#include <grpcpp/support/proto_buffer_reader.h>

namespace aura::server {
namespace {

google::protobuf::ArenaOptions OptionsWithBlock(char* block) {
  google::protobuf::ArenaOptions options;
  options.initial_block = block;
  options.initial_block_size = RequestParser::kBlockBytes;
  return options;
}

}  // namespace

RequestParser::RequestParser()
    : block_(new char[kBlockBytes]), arena_(OptionsWithBlock(block_.get())) {}

aura::v1::RetargetRequest* RequestParser::Fresh() {
  arena_.Reset();  // keeps the initial block: the next message is carved from it again
  return google::protobuf::Arena::CreateMessage<aura::v1::RetargetRequest>(&arena_);
}

const aura::v1::RetargetRequest* RequestParser::Parse(grpc::ByteBuffer* bytes) {
  aura::v1::RetargetRequest* request = Fresh();
  bool ok;
  {
    grpc::ProtoBufferReader reader(bytes);
    ok = request->ParseFromZeroCopyStream(&reader);
  }
  bytes->Clear();
  return ok ? request : nullptr;
}

const aura::v1::RetargetRequest* RequestParser::Parse(std::string_view bytes) {
  aura::v1::RetargetRequest* request = Fresh();
  return request->ParseFromArray(bytes.data(), static_cast<int>(bytes.size())) ? request : nullptr;
}

}  // namespace aura::server
