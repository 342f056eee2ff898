// TLS on a loopback port: a self-signed certificate made with the openssl program for
// 127.0.0.1; a client that trusts it is served, a plain-text client is not, TLS and a bearer
// token together serve the right token only (through the C++ client library too), and a
// server given a missing certificate file or a certificate with another key's pair refuses
// to start and says why.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "clients/cpp/client_channel.h"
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

// Writes a self-signed certificate for 127.0.0.1 and its key as dir/NAME-cert.pem and
// dir/NAME-key.pem.
void MakeSelfSigned(const fs::path& dir, const std::string& name) {
  const std::string cmd =
      "openssl req -x509 -newkey rsa:2048 -nodes -days 1 -subj /CN=127.0.0.1 "
      "-addext subjectAltName=IP:127.0.0.1 -keyout " +
      (dir / (name + "-key.pem")).string() + " -out " + (dir / (name + "-cert.pem")).string() +
      " > " + (dir / "openssl.log").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "openssl failed: " << ReadAll(dir / "openssl.log");
}

class ServerTls : public ::testing::Test {
 protected:
  void SetUp() override { StartServer(""); }
  void TearDown() override { fs::remove_all(dir_); }

  // A TLS server; with a non-empty `token`, bearer-token auth too.
  void StartServer(const std::string& token) {
    dir_ = fs::temp_directory_path() / ("aura_tls_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    MakeSelfSigned(dir_, "server");
    ServerOptions options = TestOptions();
    options.tls_cert_file = (dir_ / "server-cert.pem").string();
    options.tls_key_file = (dir_ / "server-key.pem").string();
    if (!token.empty()) {
      options.auth_token_file = (dir_ / "token").string();
      std::ofstream(options.auth_token_file) << token << "\n";
    }
    server_ = std::make_unique<TestServer>(options);
  }

  std::string Address() const { return "127.0.0.1:" + std::to_string(server_->port()); }
  std::shared_ptr<grpc::Channel> TlsChannel() const {
    grpc::SslCredentialsOptions ssl;
    ssl.pem_root_certs = ReadAll(dir_ / "server-cert.pem");
    return grpc::CreateChannel(Address(), grpc::SslCredentials(ssl));
  }
  std::unique_ptr<v1::Retargeter::Stub> TlsStub() const {
    return v1::Retargeter::NewStub(TlsChannel());
  }

  fs::path dir_;
  std::unique_ptr<TestServer> server_;
};

class ServerTlsWithToken : public ServerTls {
 protected:
  void SetUp() override { StartServer("tls-token"); }

  // One call of each Retargeter RPC with `token`; every status.
  std::vector<grpc::Status> CallEach(const std::string& token) {
    auto stub = TlsStub();
    std::vector<grpc::Status> out;
    v1::ListCharactersResponse list;
    out.push_back(stub->ListCharacters(Context(std::chrono::seconds(10), token).get(), {}, &list));
    v1::GetCharacterRequest get;
    get.set_name("bob");
    v1::Character bob;
    out.push_back(stub->GetCharacter(Context(std::chrono::seconds(10), token).get(), get, &bob));
    v1::ServerStats stats;
    out.push_back(stub->GetStats(Context(std::chrono::seconds(10), token).get(), {}, &stats));
    int responses = 0;
    out.push_back(OneFrameStream(*stub, token, &responses));
    if (out.back().ok() && responses != 1) {
      out.back() = {grpc::StatusCode::INTERNAL, std::to_string(responses) + " responses"};
    }
    return out;
  }
};

TEST_F(ServerTlsWithToken, RightTokenIsServedOnEveryCall) {
  for (const grpc::Status& s : CallEach("tls-token")) {
    EXPECT_TRUE(s.ok()) << s.error_code() << ": " << s.error_message();
  }
}

TEST_F(ServerTlsWithToken, WrongOrMissingTokenIsUnauthenticated) {
  for (const std::string token : {"", "tls-tokex"}) {
    for (const grpc::Status& s : CallEach(token)) {
      EXPECT_EQ(s.error_code(), grpc::StatusCode::UNAUTHENTICATED) << s.error_message();
    }
  }
}

TEST_F(ServerTlsWithToken, ReflectionNeedsTheTokenHealthDoesNot) {
  std::string answer;
  grpc::Status s = ListServicesByReflection(TlsChannel(), "", &answer);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::UNAUTHENTICATED) << s.error_message();
  s = ListServicesByReflection(TlsChannel(), "tls-token", &answer);
  EXPECT_TRUE(s.ok()) << s.error_message();
  EXPECT_NE(answer.find("aura.v1.Retargeter"), std::string::npos);
  EXPECT_TRUE(HealthCheck(TlsChannel()).ok());
}

// The C++ client library's Connection with a CA file and a token file.
TEST_F(ServerTlsWithToken, ClientLibraryConnectionIsServed) {
  std::ofstream(dir_ / "client-token") << "tls-token\n";
  absl::StatusOr<aura::client::Connection> c =
      aura::client::Connection::Open({.target = Address(),
                                      .tls_ca_file = (dir_ / "server-cert.pem").string(),
                                      .token_file = (dir_ / "client-token").string()});
  ASSERT_TRUE(c.ok()) << c.status();
  auto stub = v1::Retargeter::NewStub(c->channel());
  v1::ListCharactersResponse list;
  grpc::Status s = stub->ListCharacters(c->Context(std::chrono::seconds(10)).get(), {}, &list);
  EXPECT_TRUE(s.ok()) << s.error_message();
  EXPECT_EQ(list.characters_size(), 2);
}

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

TEST(ServerTlsOptions, CertificateAndKeyThatDoNotMatchAreNamed) {
  const fs::path dir = fs::temp_directory_path() / ("aura_tls_pair_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  MakeSelfSigned(dir, "one");
  MakeSelfSigned(dir, "two");
  ServerOptions options = TestOptions();
  options.tls_cert_file = (dir / "one-cert.pem").string();
  options.tls_key_file = (dir / "two-key.pem").string();
  auto server = AuraServer::Start(
      options, FakeRegistry(),
      EchoEngineFactoryForTests(std::chrono::milliseconds(0), std::make_shared<EchoCounters>()));
  fs::remove_all(dir);
  ASSERT_FALSE(server.ok());
  EXPECT_EQ(server.status().code(), absl::StatusCode::kInvalidArgument) << server.status();
  EXPECT_NE(server.status().message().find("TLS certificate and key do not match"),
            std::string::npos)
      << server.status().message();
}

}  // namespace
}  // namespace aura::server::testing
