// Parses the requests of one Retarget stream without allocating per frame.
//
// A proto3 parse first clears the message, and clearing deletes every sub-message (the frame,
// both poses, each of their joints), which the parse then allocates again: about 60 objects a
// Kinect v2 frame, 126 in all. Here each request is parsed into a message on an arena whose
// first block belongs to the parser and is reset, not freed, between requests, so a frame
// that fits the block (every valid one does) costs no heap allocation.
#pragma once

#include <memory>
#include <string_view>

#include <google/protobuf/arena.h>
#include <grpcpp/support/byte_buffer.h>

#include "aura/v1/retarget_service.pb.h"

namespace aura::server {

class RequestParser {
 public:
  // The arena's own block, bytes: a frame of 2 x 52 rotations takes about 12 kB.
  static constexpr size_t kBlockBytes = 64 * 1024;

  RequestParser();
  RequestParser(const RequestParser&) = delete;
  RequestParser& operator=(const RequestParser&) = delete;

  // The request in `bytes` (consumed), or null when they are not a RetargetRequest. The
  // message lives until the next Parse.
  const aura::v1::RetargetRequest* Parse(grpc::ByteBuffer* bytes);
  const aura::v1::RetargetRequest* Parse(std::string_view bytes);

 private:
  aura::v1::RetargetRequest* Fresh();

  std::unique_ptr<char[]> block_;
  google::protobuf::Arena arena_;
};

}  // namespace aura::server
