// Bearer-token authentication on a plain-text loopback port: without the right token every
// Retargeter call gets UNAUTHENTICATED and nothing else.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "tests/server/test_server.h"

namespace aura::server::testing {
namespace {

class ServerAuth : public ::testing::Test {
 protected:
  ServerAuth() : token_file_(WriteTokenFile("s3cret-token\n")) {
    ServerOptions options = TestOptions();
    options.auth_token_file = token_file_;
    server_ = std::make_unique<TestServer>(options);
  }
  ~ServerAuth() override { std::filesystem::remove(token_file_); }

  grpc::Status StreamWith(const std::string& token, int* responses) {
    return OneFrameStream(*server_->Stub(), token, responses);
  }

  std::string token_file_;
  std::unique_ptr<TestServer> server_;
};

TEST_F(ServerAuth, MissingTokenIsUnauthenticated) {
  int responses = -1;
  grpc::Status s = StreamWith("", &responses);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_EQ(responses, 0);
  v1::ListCharactersResponse list;
  EXPECT_EQ(server_->Stub()->ListCharacters(Context().get(), {}, &list).error_code(),
            grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_EQ(list.characters_size(), 0);
  EXPECT_EQ(server_->counters().opened, 0);
}

TEST(ServerAuthLog, RejectedStreamIsLoggedWithItsCode) {
  LogCapture log;
  {
    const std::string token_file = WriteTokenFile("s3cret-token\n");
    ServerOptions options = TestOptions();
    options.auth_token_file = token_file;
    TestServer server(options);
    auto ctx = Context(std::chrono::seconds(10), "wrong");
    auto stream = server.Stub()->Retarget(ctx.get());
    stream->WritesDone();
    EXPECT_EQ(stream->Finish().error_code(), grpc::StatusCode::UNAUTHENTICATED);
    std::filesystem::remove(token_file);
  }
  const std::string text = log.text();
  EXPECT_NE(text.find("rejected: UNAUTHENTICATED: invalid bearer token"), std::string::npos)
      << text;
}

TEST_F(ServerAuth, WrongTokenIsUnauthenticated) {
  int responses = -1;
  grpc::Status s = StreamWith("s3cret-tokex", &responses);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_EQ(s.error_message().find("s3cret"), std::string::npos);  // never echoed
  EXPECT_EQ(responses, 0);
  v1::ServerStats stats;
  EXPECT_EQ(server_->Stub()->GetStats(Context(std::chrono::seconds(5), "nope").get(), {}, &stats)
                .error_code(),
            grpc::StatusCode::UNAUTHENTICATED);
}

TEST_F(ServerAuth, RightTokenIsServed) {
  int responses = -1;
  grpc::Status s = StreamWith("s3cret-token", &responses);
  EXPECT_TRUE(s.ok()) << s.error_message();
  EXPECT_EQ(responses, 1);
  v1::ListCharactersResponse list;
  EXPECT_TRUE(server_->Stub()
                  ->ListCharacters(Context(std::chrono::seconds(5), "s3cret-token").get(), {},
                                   &list)
                  .ok());
  EXPECT_EQ(list.characters_size(), 2);
}

// Health stays open for probes; reflection is behind the token like every Retargeter call.
TEST_F(ServerAuth, ReflectionNeedsTheTokenHealthDoesNot) {
  std::string answer;
  grpc::Status s = ListServicesByReflection(server_->Channel(), "", &answer);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::UNAUTHENTICATED) << s.error_message();
  EXPECT_EQ(answer.find("aura.v1.Retargeter"), std::string::npos);
  s = ListServicesByReflection(server_->Channel(), "wrong", &answer);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::UNAUTHENTICATED) << s.error_message();
  s = ListServicesByReflection(server_->Channel(), "s3cret-token", &answer);
  EXPECT_TRUE(s.ok()) << s.error_message();
  EXPECT_NE(answer.find("aura.v1.Retargeter"), std::string::npos);
  EXPECT_TRUE(HealthCheck(server_->Channel()).ok());
}

TEST(BearerAuth, TokenFileRules) {
  EXPECT_FALSE(BearerAuth::FromTokenFile("").value().enabled());
  EXPECT_EQ(BearerAuth::FromTokenFile("/nonexistent/token").status().code(),
            absl::StatusCode::kNotFound);
  const std::string empty = WriteTokenFile("  \n");
  EXPECT_EQ(BearerAuth::FromTokenFile(empty).status().code(),
            absl::StatusCode::kInvalidArgument);
  std::filesystem::remove(empty);
  BearerAuth auth("abc");
  EXPECT_TRUE(auth.Matches("Bearer abc"));
  EXPECT_FALSE(auth.Matches("Bearer abd"));
  EXPECT_FALSE(auth.Matches("Bearer ab"));
  EXPECT_FALSE(auth.Matches("abc"));
}

}  // namespace
}  // namespace aura::server::testing
