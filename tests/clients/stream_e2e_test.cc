// End to end through the real programs: aura-server on loopback with the suite's cast, driven
// by aura-client, and compared with aura-retarget (the batch path) on the same input.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <thread>

#include "core/motion/bvh.h"
#include "core/motion/canonical_clip.h"
#include "tests/clients/process.h"

namespace aura::testing {
namespace {

using std::chrono::seconds;

struct Motion {
  Skeleton skeleton;
  std::vector<Pose> poses;
};

Motion ReadMotion(const std::string& path) {
  absl::StatusOr<BvhClip> clip = ReadBvhFile(path);
  EXPECT_TRUE(clip.ok()) << clip.status();
  if (!clip.ok()) return {};
  absl::StatusOr<CanonicalMotion> m = ReadCanonicalClip(*clip);
  EXPECT_TRUE(m.ok()) << m.status();
  if (!m.ok()) return {};
  return {m->skeleton, m->poses};
}

// Largest distance between corresponding joints over all frames, metres: what a viewer sees,
// and insensitive to quaternion sign and Euler branch choices.
double MaxJointDistance(const Motion& a, const Motion& b) {
  double worst = 0;
  JointTransforms ja, jb;
  for (size_t f = 0; f < a.poses.size(); ++f) {
    ForwardKinematics(a.skeleton, a.poses[f], &ja);
    ForwardKinematics(b.skeleton, b.poses[f], &jb);
    for (int j = 0; j < kNumJoints; ++j) {
      worst = std::max(worst, (ja.world_position[j] - jb.world_position[j]).norm());
    }
  }
  return worst;
}

std::vector<std::string> ClientArgs(const ServerProcess& server, const std::vector<std::string>& scene,
                                    std::vector<std::string> extra) {
  std::vector<std::string> argv = {AURA_CLIENT_BIN, "--target", server.target(), "--source",
                                   scene[0], scene[1], "--targets", "tall", "short",
                                   "--source-characters", "average_man", "average_woman"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return argv;
}

class StreamE2eTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scene_ = HugScene();
    ASSERT_EQ(scene_.size(), 2u) << "aura-scene could not author the hug scene";
  }
  std::vector<std::string> scene_;
};

// Streams the clip losslessly (QUEUE: every frame answered, so the files line up frame for
// frame) into dir/name/, with `extra` client flags; returns the client's --json summary, or
// null after a failed assertion.
nlohmann::json StreamLosslessly(const ServerProcess& server, const std::vector<std::string>& scene,
                                const std::string& dir, const std::string& name,
                                std::vector<std::string> extra = {}) {
  std::vector<std::string> flags = {"--policy", "queue", "--as-fast-as-possible", "--out",
                                    dir + "/" + name, "--json"};
  flags.insert(flags.end(), extra.begin(), extra.end());
  const std::string log_path = dir + "/" + name + ".log";
  const int code = RunProgram(ClientArgs(server, scene, flags), log_path, seconds(300));
  const std::string log = ReadFile(log_path);
  EXPECT_EQ(code, 0) << log;
  // The summary follows the client's progress lines.
  const size_t start = log.find("\n{");
  EXPECT_NE(start, std::string::npos) << log;
  if (code != 0 || start == std::string::npos) return nlohmann::json();
  return nlohmann::json::parse(log.substr(start + 1));
}

TEST_F(StreamE2eTest, StreamedClipMatchesBatchRetarget) {
  const std::string dir = TestDir("streamed_matches_batch");
  const int batch = RunProgram({AURA_RETARGET_BIN, "--source", scene_[0], scene_[1], "--targets",
                                "tall", "short", "--assets", AURA_TEST_CAST_DIR, "--out",
                                dir + "/batch", "--source-characters", "average_man",
                                // Both at the session defaults (the guard off).
                                "average_woman", "--threads", "2", "--quiet"},
                               dir + "/batch.log", seconds(300));
  ASSERT_EQ(batch, 0) << ReadFile(dir + "/batch.log");

  ServerProcess server(dir + "/server.log");
  ASSERT_NE(server.port(), 0) << ReadFile(dir + "/server.log");
  const nlohmann::json summary = StreamLosslessly(server, scene_, dir, "stream");
  ASSERT_TRUE(summary.contains("guarded_vertices"));
  EXPECT_EQ(summary["guarded_vertices"].get<int>(), 0);

  for (const char* target : {"tall", "short"}) {
    const Motion b = ReadMotion(dir + "/batch/" + target + ".bvh");
    const Motion s = ReadMotion(dir + "/stream/" + target + ".bvh");
    ASSERT_GT(b.poses.size(), 0u);
    ASSERT_EQ(b.poses.size(), s.poses.size()) << target;
    EXPECT_LT((b.skeleton.rest_positions - s.skeleton.rest_positions).cwiseAbs().maxCoeff(), 1e-9);
    // The same engine on the same frames: only floating-point noise (BVH text round trip,
    // Euler angles) may differ.
    EXPECT_LT(MaxJointDistance(b, s), 1e-4) << target;
  }

  // A stream may ask for the penetration guard: the hug's bodies meet, so the guard finds
  // vertices to solve out and the poses change. (Not compared with the guarded batch: which
  // vertices count as inside is a threshold, so the text round trip's 1e-12 can flip one
  // and the solves part by millimetres for a few frames.)
  const nlohmann::json guarded =
      StreamLosslessly(server, scene_, dir, "guarded", {"--guard-rounds", "2"});
  ASSERT_TRUE(guarded.contains("guarded_vertices"));
  EXPECT_GT(guarded["guarded_vertices"].get<int>(), 0);
  for (const char* target : {"tall", "short"}) {
    const Motion plain = ReadMotion(dir + "/stream/" + target + ".bvh");
    const Motion with_guard = ReadMotion(dir + "/guarded/" + target + ".bvh");
    ASSERT_EQ(plain.poses.size(), with_guard.poses.size()) << target;
    EXPECT_GT(MaxJointDistance(plain, with_guard), 1e-3) << target;
  }
}

TEST_F(StreamE2eTest, ClientThatDisappearsMidStreamLeavesOthersRunning) {
  const std::string dir = TestDir("disconnect");
  ServerProcess server(dir + "/server.log");
  ASSERT_NE(server.port(), 0) << server.process().Log();

  // The survivor: paced in real time for the whole clip, lossless so it can be checked.
  ChildProcess survivor(ClientArgs(server, scene_, {"--policy", "queue", "--out", dir + "/out"}),
                        dir + "/survivor.log");
  // One client cancels its call after 5 frames; another is killed outright (no goodbye at
  // all, as a crashed game would leave the server).
  ChildProcess quitter(ClientArgs(server, scene_, {"--cancel-after", "5"}), dir + "/quitter.log");
  ChildProcess victim(ClientArgs(server, scene_, {}), dir + "/victim.log");
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  victim.Signal(SIGKILL);

  EXPECT_NE(quitter.Wait(seconds(60)).value_or(0), 0) << quitter.Log();
  EXPECT_EQ(victim.Wait(seconds(10)).value_or(-1), 128 + SIGKILL);
  ASSERT_EQ(survivor.Wait(seconds(120)).value_or(-1), 0) << survivor.Log();
  EXPECT_NE(survivor.Log().find("0 dropped"), std::string::npos) << survivor.Log();
  EXPECT_EQ(ReadMotion(dir + "/out/tall.bvh").poses.size(),
            ReadMotion(scene_[0]).poses.size());

  // The server is still up and has closed the abandoned streams.
  const int after = RunProgram(ClientArgs(server, scene_, {"--max-frames", "3", "--as-fast-as-possible"}),
                               dir + "/after.log", seconds(60));
  EXPECT_EQ(after, 0) << ReadFile(dir + "/after.log");
}

}  // namespace
}  // namespace aura::testing
