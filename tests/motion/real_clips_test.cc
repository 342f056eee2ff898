// The shipped captures: the salsa pair (/work/shared/data) and Debian's CMU clips. Skipped
// when the files are absent.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "core/motion/bone_direction_retarget.h"
#include "core/motion/skeleton_from_bvh.h"
#include "tests/motion/test_skeletons.h"

namespace aura {
namespace {

const std::string kSalsa = std::string(AURA_SHARED_DIR) + "/data/motions/salsa/";
const std::string kCmu = "/usr/share/assimp/models/BVH/";

TEST(RealClips, SalsaPairReadsMapsAndStaysApart) {
  const std::string a = kSalsa + "60_01_scaled.bvh", b = kSalsa + "61_01_scaled.bvh";
  if (!std::filesystem::exists(a) || !std::filesystem::exists(b)) GTEST_SKIP() << "no salsa data";
  const Skeleton tmpl = testing::TestSkeleton(true);
  RetargetOptions options;
  options.source_scale = 1 / 0.7;  // README: the skeleton is about 0.7 of a real person
  std::vector<RetargetedMotion> motions;
  std::vector<Skeleton> actors;
  for (const std::string& path : {a, b}) {
    absl::StatusOr<BvhClip> clip = ReadBvhFile(path);
    ASSERT_TRUE(clip.ok()) << clip.status();
    EXPECT_EQ(clip->NumFrames(), 2242);
    EXPECT_NEAR(1 / clip->frame_time_s, 120, 0.01);
    EXPECT_TRUE(clip->warnings.empty());
    absl::StatusOr<BvhJointMapping> source = AutoMapBvhJoints(*clip);
    ASSERT_TRUE(source.ok()) << source.status();
    EXPECT_EQ(source->map_name, "poser");
    EXPECT_EQ(source->num_mapped, 39);  // all but spine2, the toes, the ten third finger segments
    const double stature = SourceRestStature(*clip, *source);
    std::printf("[salsa] %s: stature %.3f units -> %.3f m at scale %.4f\n", path.c_str(), stature,
                stature * options.source_scale, options.source_scale);
    absl::StatusOr<Skeleton> actor =
        EstimateSkeletonFromBvh(*clip, *source, options.source_scale, tmpl);
    ASSERT_TRUE(actor.ok());
    absl::StatusOr<RetargetedMotion> motion = RetargetClip(*clip, *source, *actor, options);
    ASSERT_TRUE(motion.ok()) << motion.status();
    motions.push_back(*std::move(motion));
    actors.push_back(*actor);
  }
  double lo = 1e9, hi = 0, lo3 = 1e9, hi3 = 0, lowest_foot = 1e9, highest_low_foot = -1e9;
  JointTransforms fk;
  for (int f = 0; f < 2242; ++f) {
    const double d = (motions[0].poses[f].root_position - motions[1].poses[f].root_position)
                         .cwiseProduct(Eigen::Vector3d(1, 0, 1))
                         .norm();
    lo = std::min(lo, d);
    hi = std::max(hi, d);
    const double d3 =
        (motions[0].poses[f].root_position - motions[1].poses[f].root_position).norm();
    lo3 = std::min(lo3, d3);
    hi3 = std::max(hi3, d3);
    for (int p = 0; p < 2; ++p) {
      ForwardKinematics(actors[p], motions[p].poses[f], &fk);
      const double foot =
          std::min({fk.world_position[kLeftAnkle].y(), fk.world_position[kRightAnkle].y(),
                    fk.world_position[kLeftFoot].y(), fk.world_position[kRightFoot].y()});
      lowest_foot = std::min(lowest_foot, foot);
      highest_low_foot = std::max(highest_low_foot, foot);
    }
  }
  const double k = options.source_scale;
  std::printf(
      "[salsa] root-to-root horizontal %.3f .. %.3f m (%.3f .. %.3f file units), 3-D %.3f .. "
      "%.3f m (%.3f .. %.3f units); lowest foot joint per frame %.3f .. %.3f m\n",
      lo, hi, lo / k, hi / k, lo3, hi3, lo3 / k, hi3 / k, lowest_foot, highest_low_foot);
  EXPECT_GT(lo, 0.2);
  EXPECT_LT(hi, 2.8);
  EXPECT_GT(lowest_foot, -0.10);      // feet near the ground, not through it
  EXPECT_LT(highest_low_foot, 0.60);  // ... and one foot always near it (no long flights)
}

TEST(RealClips, CmuAssimpClipsReadAndMap) {
  if (!std::filesystem::exists(kCmu + "01_01.bvh")) GTEST_SKIP() << "assimp-testmodels absent";
  const Skeleton tmpl = testing::TestSkeleton(true);
  for (const char* name : {"01_01.bvh", "01_03.bvh", "Boxing_Toes.bvh"}) {
    absl::StatusOr<BvhClip> clip = ReadBvhFile(kCmu + name);
    ASSERT_TRUE(clip.ok()) << clip.status();
    absl::StatusOr<BvhJointMapping> source = AutoMapBvhJoints(*clip);
    ASSERT_TRUE(source.ok()) << name << ": " << source.status();
    RetargetOptions options;
    options.source_height_m = 1.75;
    absl::StatusOr<double> scale = SourceScale(*clip, *source, options);
    ASSERT_TRUE(scale.ok());
    // Retarget a stride of frames onto the default-like A-pose skeleton.
    BvhClip head = *clip;
    head.frames = clip->frames.topRows(std::min(clip->NumFrames(), 200));
    absl::StatusOr<RetargetedMotion> motion = RetargetClip(head, *source, tmpl, options);
    ASSERT_TRUE(motion.ok()) << motion.status();
    for (const Pose& p : motion->poses) ASSERT_TRUE(p.root_position.allFinite());
    std::printf(
        "[cmu] %s: %d frames at %.1f fps, map %s (%d joints), scale %.4f m/unit, %zu "
        "warnings%s%s\n",
        name, clip->NumFrames(), 1 / clip->frame_time_s, source->map_name.c_str(),
        source->num_mapped, *scale, clip->warnings.size(), clip->warnings.empty() ? "" : ": ",
        clip->warnings.empty() ? "" : clip->warnings[0].c_str());
    if (std::string(name) == "Boxing_Toes.bvh") {
      EXPECT_EQ(source->map_name, "mocap");
      EXPECT_EQ(clip->warnings.size(), 1u);  // header 3069, 3070 data lines
      EXPECT_EQ(clip->NumFrames(), 3070);
    } else {
      EXPECT_EQ(source->map_name, "cmu");
      EXPECT_TRUE(clip->warnings.empty());
    }
  }
}

}  // namespace
}  // namespace aura
