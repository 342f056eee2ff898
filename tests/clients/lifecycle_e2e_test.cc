// End to end: authentication on and off, SIGTERM while streams are open, and aura-load's
// bounded run, each against a real aura-server process on loopback.
#include <signal.h>

#include <fstream>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/clients/process.h"

namespace aura::testing {
namespace {

using std::chrono::seconds;

std::vector<std::string> ShortStream(const std::string& target, const std::vector<std::string>& scene,
                                     std::vector<std::string> extra = {}) {
  std::vector<std::string> argv = {AURA_CLIENT_BIN, "--target", target, "--source", scene[0],
                                   scene[1], "--targets", "tall", "short", "--source-characters",
                                   "average_man", "average_woman", "--max-frames", "5",
                                   "--as-fast-as-possible", "--deadline-s", "60"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return argv;
}

class LifecycleE2eTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scene_ = HugScene();
    ASSERT_EQ(scene_.size(), 2u) << "aura-scene could not author the hug scene";
  }
  std::vector<std::string> scene_;
};

TEST_F(LifecycleE2eTest, AuthenticationOffAcceptsAnyClient) {
  const std::string dir = TestDir("auth_off");
  ServerProcess server(dir + "/server.log");
  ASSERT_NE(server.port(), 0) << server.process().Log();
  EXPECT_EQ(RunProgram(ShortStream(server.target(), scene_), dir + "/c.log"), 0)
      << ReadFile(dir + "/c.log");
}

TEST_F(LifecycleE2eTest, AuthenticationOnNeedsTheToken) {
  const std::string dir = TestDir("auth_on");
  std::ofstream(dir + "/token") << "s3cret-token\n";
  std::ofstream(dir + "/wrong") << "guess\n";
  ServerProcess server(dir + "/server.log", {"--auth-token-file", dir + "/token"});
  ASSERT_NE(server.port(), 0) << server.process().Log();

  EXPECT_EQ(RunProgram(ShortStream(server.target(), scene_, {"--token-file", dir + "/token"}),
                       dir + "/good.log"), 0)
      << ReadFile(dir + "/good.log");
  for (const char* bad : {"none", "wrong"}) {
    std::vector<std::string> extra;
    if (std::string(bad) == "wrong") extra = {"--token-file", dir + "/wrong"};
    const std::string log = dir + "/" + bad + ".log";
    EXPECT_NE(RunProgram(ShortStream(server.target(), scene_, extra), log), 0) << bad;
    EXPECT_NE(ReadFile(log).find("UNAUTHENTICATED"), std::string::npos) << ReadFile(log);
  }
}

TEST_F(LifecycleE2eTest, SigtermWithOpenStreamsExitsWithinTheBound) {
  const std::string dir = TestDir("shutdown");
  ServerProcess server(dir + "/server.log");
  ASSERT_NE(server.port(), 0) << server.process().Log();
  // Three streams that would run for 30 s if nobody stopped them.
  ChildProcess load({AURA_LOAD_BIN, "--target", server.target(), "--streams", "3", "--fps", "30",
                     "--seconds", "30", "--source", scene_[0], scene_[1], "--json"},
                    dir + "/load.log");
  std::this_thread::sleep_for(seconds(2));
  const auto signalled = std::chrono::steady_clock::now();
  server.process().Signal(SIGTERM);
  // Grace 2 s (ServerProcess) plus the server's own drain; its backstop is grace + 10 s.
  const std::optional<int> code = server.process().Wait(seconds(12));
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - signalled).count();
  ASSERT_TRUE(code.has_value()) << "aura-server still running 12 s after SIGTERM";
  EXPECT_EQ(*code, 0) << server.process().Log();
  EXPECT_LT(took, 12.0);
  // The load's streams end (with an error status) instead of waiting out their 30 s.
  const std::optional<int> load_code = load.Wait(seconds(15));
  ASSERT_TRUE(load_code.has_value()) << "aura-load kept running after the server left";
  EXPECT_NE(*load_code, 0) << load.Log();
}

TEST_F(LifecycleE2eTest, LoadRunIsBoundedAndReportsJson) {
  const std::string dir = TestDir("load");
  ServerProcess server(dir + "/server.log");
  ASSERT_NE(server.port(), 0) << server.process().Log();
  ChildProcess load({AURA_LOAD_BIN, "--target", server.target(), "--streams", "2", "--fps", "20",
                     "--seconds", "2", "--ramp-seconds", "0.5", "--source", scene_[0], scene_[1],
                     "--json"},
                    dir + "/load.log");
  ASSERT_EQ(load.Wait(seconds(60)).value_or(-1), 0) << load.Log();
  const std::string log = load.Log();
  const size_t json_start = log.find("\n{");
  ASSERT_NE(json_start, std::string::npos) << log;
  const nlohmann::json report = nlohmann::json::parse(log.substr(json_start + 1));
  EXPECT_EQ(report["errors"], 0);
  EXPECT_EQ(report["streams"], 2);
  EXPECT_EQ(report["frames_sent"], 80);
  EXPECT_GT(report["frames_received"].get<int>(), 0);
  EXPECT_GT(report["latency_ms"]["p50_ms"].get<double>(), 0);
  EXPECT_FALSE(report["server"].is_null());
}

TEST(LoadE2eTest, RefusesNonLoopbackTargets) {
  const std::string dir = TestDir("load_remote");
  EXPECT_NE(RunProgram({AURA_LOAD_BIN, "--target", "example.com:50051", "--source",
                        AURA_LOAD_BIN, AURA_LOAD_BIN},
                       dir + "/load.log"),
            0);
  EXPECT_NE(ReadFile(dir + "/load.log").find("loopback"), std::string::npos);
}

}  // namespace
}  // namespace aura::testing
