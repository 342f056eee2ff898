// The engine's quality bar on short generated scenes (1.5 s clips, so the suite stays fast;
// the full-length table comes from aura-retarget): a
// shoulder rub, a handshake and a punch authored on the average pair, retargeted by the batch
// program's own path onto pairs of other heights and builds. The punch onto short + thin is
// the case the contact falloff of eq. (10) exists for (session_options.h): with the paper's
// profile its fist stays off the thin torso (contact 0.86). (Not here: the shoulder rub onto
// tall + heavy is within the bars but its naive retargeting keeps the contact too, 0.94; a
// hug compressed into 1.5 s, onto short + thin, sinks 3.6 cm into the partner against the
// source's 0.9 cm, where the 4 s hug of the table stays within 1 cm.) The aura method must
// keep contact_preservation >= 0.9, hold the penetration within 1 cm of the source's, and
// keep the bone directions within 10 degrees; the naive method, on the same runs, must lose
// the contact.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <map>

#include "core/motion/position_clip.h"
#include "core/retarget/batch_retarget.h"
#include "core/scene/scene_author.h"
#include "core/scene/scene_output.h"
#include "tests/retarget/cast_fixture.h"

namespace aura {
namespace {

namespace fs = std::filesystem;
using testing_retarget::Character;

// The scene's two clips, authored once per kind into a temporary directory.
std::string SceneDir(scene::SceneKind kind) {
  static std::map<scene::SceneKind, std::string> dirs;
  auto it = dirs.find(kind);
  if (it != dirs.end()) return it->second;
  const std::array<RuntimeCharacter, 2> actors = {Character("average_man"),
                                                  Character("average_woman")};
  scene::AuthorOptions options;
  options.fps = 30;
  options.seconds = 1.5;
  absl::StatusOr<scene::AuthoredScene> authored = scene::AuthorScene(kind, actors, options);
  EXPECT_TRUE(authored.ok()) << authored.status();
  if (!authored.ok()) return "";
  const fs::path dir = fs::temp_directory_path() /
                       ("aura_quality_" + std::to_string(::getpid()) + "_" +
                        std::to_string(static_cast<int>(kind)));
  fs::create_directories(dir);
  // Kinect v2 joint positions of the same motion too, for the joint-position input.
  const absl::Status written = scene::WriteSceneClips(
      *authored, {&actors[0].model->body.skeleton, &actors[1].model->body.skeleton}, dir.string(),
      &KinectV2Layout());
  EXPECT_TRUE(written.ok()) << written;
  return dirs.emplace(kind, dir.string()).first->second;
}

// The bars hold for the program's guarded runs (aura-retarget --guard-rounds 2): the guard is
// off by default, as in a stream.
constexpr int kGuardRounds = 2;

nlohmann::json Retarget(scene::SceneKind kind, const std::array<std::string, 2>& targets,
                        RetargetMethod method,
                        double penetration_reweight = SessionOptions{}.penetration_reweight,
                        const std::string& extension = ".bvh", int guard_rounds = kGuardRounds) {
  const std::string dir = SceneDir(kind);
  BatchRequest request;
  request.sources = {dir + "/a" + extension, dir + "/b" + extension};
  request.targets = targets;
  request.source_characters = {"average_man", "average_woman"};
  request.assets_dir = AURA_TEST_CAST_DIR;
  request.out_dir = dir + "/" + RetargetMethodName(method) + "_" + targets[0] + "_" + targets[1];
  request.session.method = method;
  request.session.penetration_reweight = penetration_reweight;
  request.session.guard_rounds = guard_rounds;
  request.out_dir += "_reweight_" + std::to_string(penetration_reweight) + "_guard_" +
                     std::to_string(guard_rounds) + extension;
  absl::StatusOr<BatchResult> result = RunBatchRetarget(request);
  EXPECT_TRUE(result.ok()) << result.status();
  return result.ok() ? result->report : nlohmann::json();
}

struct Case {
  scene::SceneKind kind;
  std::array<std::string, 2> targets;
};

class QualityThresholdTest : public testing::TestWithParam<Case> {};

TEST_P(QualityThresholdTest, AuraKeepsTheInteractionAndNaiveLosesIt) {
  const Case& c = GetParam();
  const nlohmann::json aura = Retarget(c.kind, c.targets, RetargetMethod::kAura);
  const nlohmann::json naive = Retarget(c.kind, c.targets, RetargetMethod::kNaive);
  ASSERT_TRUE(aura.contains("contact_preservation") && naive.contains("contact_preservation"));
  const double contact = aura["contact_preservation"].get<double>();
  const double penetration = aura["penetration_cm"]["max"].get<double>();
  const double source_penetration = aura["penetration_cm"]["source_max"].get<double>();
  const double bone = aura["bone_direction_error_deg"]["mean"].get<double>();
  std::printf("  %s -> %s, %s: aura contact %.3f, penetration %.2f cm (source %.2f), bone %.2f deg;"
              " naive contact %.3f\n",
              std::string(scene::SceneKindName(c.kind)).c_str(), c.targets[0].c_str(),
              c.targets[1].c_str(), contact, penetration, source_penetration, bone,
              naive["contact_preservation"].get<double>());
  EXPECT_GE(contact, 0.9);
  EXPECT_LE(penetration, source_penetration + 1.0);
  EXPECT_LE(bone, 10.0);
  EXPECT_LT(naive["contact_preservation"].get<double>(), contact - 0.3);
  EXPECT_GT(aura["solver"]["converged_fraction"].get<double>(), 0.9);
}

// A remedy for target penetration (`on` with it, `off` without, same run otherwise) leaves the
// deepest point at least 2 mm shallower and keeps the contact.
void ExpectShallowerWithContactKept(const nlohmann::json& on, const nlohmann::json& off,
                                    const char* remedy) {
  ASSERT_TRUE(on.contains("penetration_cm") && off.contains("penetration_cm"));
  const double with = on["penetration_cm"]["max"].get<double>();
  const double without = off["penetration_cm"]["max"].get<double>();
  std::printf("  penetration max %.2f cm with %s, %.2f cm without\n", with, remedy, without);
  EXPECT_LT(with, without - 0.2);
  EXPECT_GE(on["contact_preservation"].get<double>(), 0.9);
}

// The penetration reweighting (session_options.h, off by default) on the shoulder rub onto
// short + thin, whose short hand sinks into the thin shoulder as the contact ends: with it the
// deepest point is shallower, and the contact stays.
TEST(PenetrationReweightTest, HoldsTheHandOutOfThePartnersShoulder) {
  const std::array<std::string, 2> targets = {"short", "thin"};
  const nlohmann::json on =
      Retarget(scene::SceneKind::kShoulderRub, targets, RetargetMethod::kAura, 8.0, ".bvh", 0);
  const nlohmann::json off =
      Retarget(scene::SceneKind::kShoulderRub, targets, RetargetMethod::kAura, 1.0, ".bvh", 0);
  ExpectShallowerWithContactKept(on, off, "the reweighting");
}

// The penetration guard (penetration_guard.h, kGuardRounds rounds) on the shoulder rub onto tall +
// heavy, where the tall hand sinks into the heavy shoulder without it: shallower with it, the
// contact kept.
TEST(PenetrationGuardTest, PushesTheHandOutOfThePartnersShoulder) {
  const std::array<std::string, 2> targets = {"tall", "heavy"};
  const double reweight_off = SessionOptions{}.penetration_reweight;
  const nlohmann::json on = Retarget(scene::SceneKind::kShoulderRub, targets, RetargetMethod::kAura,
                                     reweight_off, ".bvh", kGuardRounds);
  const nlohmann::json off =
      Retarget(scene::SceneKind::kShoulderRub, targets, RetargetMethod::kAura, reweight_off, ".bvh", 0);
  ExpectShallowerWithContactKept(on, off, "the guard");
}

// A capture rig's joint positions of the handshake (what a Kinect v2 would record of the
// authored motion: 25 points, no finger joints but the hand tip and thumb) retarget through
// the same batch path: the skeleton fitted to the positions each frame, the interaction kept
// as from the BVH clips, within the same bars.
TEST(JointPositionInputTest, KinectPositionsOfTheHandshakeKeepItsInteraction) {
  const std::array<std::string, 2> targets = {"tall", "heavy"};
  const nlohmann::json csv = Retarget(scene::SceneKind::kHandshake, targets, RetargetMethod::kAura,
                                      SessionOptions{}.penetration_reweight, ".csv");
  const nlohmann::json bvh = Retarget(scene::SceneKind::kHandshake, targets, RetargetMethod::kAura);
  ASSERT_TRUE(csv.contains("contact_preservation") && bvh.contains("contact_preservation"));
  EXPECT_EQ(csv["source_format"], "joint_positions");
  EXPECT_EQ(csv["source_layout"], "kinect_v2");
  EXPECT_EQ(csv["frames"], bvh["frames"]);
  const double contact = csv["contact_preservation"].get<double>();
  const double penetration = csv["penetration_cm"]["max"].get<double>();
  const double source_penetration = csv["penetration_cm"]["source_max"].get<double>();
  std::printf("  handshake from Kinect v2 positions -> tall, heavy: contact %.3f (BVH %.3f), "
              "penetration %.2f cm (source %.2f), bone %.2f deg\n",
              contact, bvh["contact_preservation"].get<double>(), penetration, source_penetration,
              csv["bone_direction_error_deg"]["mean"].get<double>());
  EXPECT_GE(contact, 0.9);
  EXPECT_LE(penetration, source_penetration + 1.0);
  EXPECT_LE(csv["bone_direction_error_deg"]["mean"].get<double>(), 10.0);
  EXPECT_GT(csv["solver"]["converged_fraction"].get<double>(), 0.9);
}

// Millimetre files (as Azure Kinect writes) are refused without a scale, by the actors'
// implausible stature, and read with one; BVH and positions do not mix.
TEST(JointPositionInputTest, MillimetreFilesNeedTheirScaleAndFormatsDoNotMix) {
  const std::string dir = SceneDir(scene::SceneKind::kHandshake);
  for (const char* actor : {"a", "b"}) {
    absl::StatusOr<PositionClip> metres = ReadPositionCsv(dir + "/" + actor + ".csv", 1000.0);
    ASSERT_TRUE(metres.ok()) << metres.status();
    ASSERT_TRUE(WritePositionCsv(*metres, dir + "/" + actor + "_mm.csv").ok());
  }
  BatchRequest request;
  request.sources = {dir + "/a_mm.csv", dir + "/b_mm.csv"};
  request.targets = {"tall", "heavy"};
  request.source_characters = {"average_man", "average_woman"};
  request.assets_dir = AURA_TEST_CAST_DIR;
  request.out_dir = dir + "/mm";
  request.max_frames = 3;
  absl::StatusOr<BatchResult> refused = RunBatchRetarget(request);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(std::string(refused.status().message()).find("--source-scale"), std::string::npos)
      << refused.status();
  request.source_scale = 0.001;
  absl::StatusOr<BatchResult> scaled = RunBatchRetarget(request);
  ASSERT_TRUE(scaled.ok()) << scaled.status();
  EXPECT_EQ(scaled->report["frames"], 3);
  EXPECT_DOUBLE_EQ(scaled->report["source_scale_m_per_unit"].get<double>(), 0.001);
  request.sources = {dir + "/a.bvh", dir + "/b.csv"};
  absl::StatusOr<BatchResult> mixed = RunBatchRetarget(request);
  ASSERT_FALSE(mixed.ok());
  EXPECT_NE(std::string(mixed.status().message()).find("both be BVH files or both"),
            std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(
    ShortScenes, QualityThresholdTest,
    testing::Values(Case{scene::SceneKind::kShoulderRub, {"heavy", "short"}},
                    Case{scene::SceneKind::kHandshake, {"tall", "heavy"}},
                    Case{scene::SceneKind::kHandshake, {"short", "thin"}},
                    Case{scene::SceneKind::kShoulderRub, {"short", "thin"}},
                    Case{scene::SceneKind::kPunch, {"short", "thin"}}),
    [](const testing::TestParamInfo<Case>& info) {
      std::string name = std::string(scene::SceneKindName(info.param.kind)) + "_" +
                         info.param.targets[0] + "_" + info.param.targets[1];
      for (char& ch : name) {
        if (ch == '-') ch = '_';
      }
      return name;
    });

}  // namespace
}  // namespace aura
