// RequestParser: the same messages as a plain parse, garbage refused, and the message valid
// until the next request (what the reactor relies on).
#include "server/request_parser.h"

#include <gtest/gtest.h>

#include <string>

#include <google/protobuf/util/message_differencer.h>
#include <grpcpp/support/proto_buffer_writer.h>

#include "tests/server/test_server.h"

namespace aura::server {
namespace {

using google::protobuf::util::MessageDifferencer;

grpc::ByteBuffer ToByteBuffer(const v1::RetargetRequest& request) {
  grpc::ByteBuffer buffer;
  bool own = false;
  EXPECT_TRUE(
      grpc::SerializationTraits<v1::RetargetRequest>::Serialize(request, &buffer, &own).ok());
  return buffer;
}

TEST(RequestParser, GivesWhatWasSentSessionThenFrames) {
  RequestParser parser;
  const v1::RetargetRequest session = testing::SessionRequest();
  grpc::ByteBuffer bytes = ToByteBuffer(session);
  const v1::RetargetRequest* parsed = parser.Parse(&bytes);
  ASSERT_NE(parsed, nullptr);
  EXPECT_TRUE(MessageDifferencer::Equals(*parsed, session));
  for (int f = 0; f < 5; ++f) {
    const v1::RetargetRequest frame = testing::FrameRequest(f);
    grpc::ByteBuffer frame_bytes = ToByteBuffer(frame);
    parsed = parser.Parse(&frame_bytes);
    ASSERT_NE(parsed, nullptr);
    EXPECT_TRUE(MessageDifferencer::Equals(*parsed, frame)) << "frame " << f;
    EXPECT_FALSE(parsed->has_session());  // nothing of the previous request is left over
  }
}

TEST(RequestParser, RefusesBytesThatAreNotARequest) {
  RequestParser parser;
  EXPECT_EQ(parser.Parse(std::string_view("\xff\xff\xff\xff garbage", 12)), nullptr);
  // ... and parses the next good one.
  const std::string good = testing::FrameRequest(7).SerializeAsString();
  const v1::RetargetRequest* parsed = parser.Parse(good);
  ASSERT_NE(parsed, nullptr);
  EXPECT_EQ(parsed->frame().frame_number(), 7u);
}

TEST(RequestParser, AFrameLargerThanTheBlockStillParses) {
  RequestParser parser;
  v1::RetargetRequest big = testing::FrameRequest(1);
  for (int i = 0; i < 4000; ++i) big.mutable_frame()->mutable_source_a()->add_rotations()->set_w(1);
  ASSERT_GT(big.ByteSizeLong(), RequestParser::kBlockBytes / 4);
  const std::string bytes = big.SerializeAsString();
  const v1::RetargetRequest* parsed = parser.Parse(bytes);
  ASSERT_NE(parsed, nullptr);
  EXPECT_TRUE(MessageDifferencer::Equals(*parsed, big));
}

}  // namespace
}  // namespace aura::server
