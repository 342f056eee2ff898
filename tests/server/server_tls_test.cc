// TLS on a loopback port: a self-signed certificate made with the openssl program for
// 127.0.0.1; a client that trusts it is served, a plain-text client is not, and a server
// given a certificate file that does not exist refuses to start and names the flag.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/server/test_server.h"

namespace aura::server::testing {
namespace {

namespace fs = std::filesystem;

std::string ReadAll(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class ServerTls : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("aura_tls_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    const std::string cmd =
        "openssl req -x509 -newkey rsa:2048 -nodes -days 1 -subj /CN=127.0.0.1 "
        "-addext subjectAltName=IP:127.0.0.1 -keyout " + (dir_ / "key.pem").string() +
        " -out " + (dir_ / "cert.pem").string() + " > " + (dir_ / "openssl.log").string() +
        " 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << "openssl failed: " << ReadAll(dir_ / "openssl.log");
    ServerOptions options = TestOptions();
    options.tls_cert_file = (dir_ / "cert.pem").string();
    options.tls_key_file = (dir_ / "key.pem").string();
    server_ = std::make_unique<TestServer>(options);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Address() const { return "127.0.0.1:" + std::to_string(server_->port()); }
  std::unique_ptr<v1::Retargeter::Stub> TlsStub() const {
    grpc::SslCredentialsOptions ssl;
    ssl.pem_root_certs = ReadAll(dir_ / "cert.pem");
    return v1::Retargeter::NewStub(grpc::CreateChannel(Address(), grpc::SslCredentials(ssl)));
  }

  fs::path dir_;
  std::unique_ptr<TestServer> server_;
};

TEST_F(ServerTls, TrustingClientIsServedOverTls) {
  auto stub = TlsStub();
  v1::ListCharactersResponse list;
  const grpc::Status listed = stub->ListCharacters(Context().get(), {}, &list);
  ASSERT_TRUE(listed.ok()) << listed.error_message();
  EXPECT_EQ(list.characters_size(), 2);

  auto ctx = Context(std::chrono::seconds(10));
  auto stream = stub->Retarget(ctx.get());
  ASSERT_TRUE(stream->Write(SessionRequest()));
  ASSERT_TRUE(stream->Write(FrameRequest(0)));
  stream->WritesDone();
  v1::RetargetResponse r;
  int responses = 0;
  while (stream->Read(&r)) ++responses;
  EXPECT_TRUE(stream->Finish().ok());
  EXPECT_EQ(responses, 1);
}

TEST_F(ServerTls, PlainTextClientIsNotServed) {
  auto stub = v1::Retargeter::NewStub(
      grpc::CreateChannel(Address(), grpc::InsecureChannelCredentials()));
  v1::ListCharactersResponse list;
  const grpc::Status s =
      stub->ListCharacters(Context(std::chrono::seconds(3)).get(), {}, &list);
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(list.characters_size(), 0);
}

TEST(ServerTlsOptions, MissingCertificateFileNamesTheFlag) {
  ServerOptions options = TestOptions();
  options.tls_cert_file = "/nonexistent/aura-cert.pem";
  options.tls_key_file = "/nonexistent/aura-key.pem";
  auto server = AuraServer::Start(options, FakeRegistry(), EchoEngineFactoryForTests(
                                                               std::chrono::milliseconds(0),
                                                               std::make_shared<EchoCounters>()));
  ASSERT_FALSE(server.ok());
  EXPECT_NE(server.status().message().find("--tls-cert"), std::string::npos)
      << server.status().message();
}

}  // namespace
}  // namespace aura::server::testing
