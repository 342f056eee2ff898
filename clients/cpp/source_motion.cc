#include "clients/cpp/source_motion.h"

#include <algorithm>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "core/motion/bone_direction_retarget.h"
#include "core/motion/skeleton_from_bvh.h"

namespace aura::client {
namespace {

constexpr double kAssumedStature_m = 1.70;  // as batch_retarget.cc

}  // namespace

absl::StatusOr<SourcePair> LoadSourcePair(const std::array<std::string, 2>& bvh_paths,
                                          double source_scale, double source_height_m) {
  SourcePair pair;
  for (int i = 0; i < 2; ++i) {
    absl::StatusOr<BvhClip> clip = ReadBvhFile(bvh_paths[i]);
    if (!clip.ok()) return clip.status();
    absl::StatusOr<BvhJointMapping> map = AutoMapBvhJoints(*clip);
    if (!map.ok()) {
      return absl::Status(map.status().code(), absl::StrCat(bvh_paths[i], ": ", map.status().message()));
    }
    pair.clip[i] = *std::move(clip);
    pair.map[i] = *std::move(map);
  }
  RetargetOptions options;
  if (source_scale > 0) {
    options.source_scale = source_scale;
    pair.scale_rule = "given (--source-scale)";
  } else if (source_height_m > 0) {
    options.source_height_m = source_height_m;
    pair.scale_rule = absl::StrFormat("from a stature of %.3f m (--source-height)", source_height_m);
  } else if (pair.map[0].map_name == "canonical") {
    options.source_scale = 1.0;
    pair.scale_rule = "1 (canonical clip, metres)";
  } else {
    options.source_height_m = kAssumedStature_m;
    pair.scale_rule = absl::StrFormat("assumed: a %.2f m stature", kAssumedStature_m);
  }
  absl::StatusOr<double> scale = SourceScale(pair.clip[0], pair.map[0], options);
  if (!scale.ok()) return scale.status();
  pair.scale_m_per_unit = *scale;
  pair.frame_time_s = pair.clip[0].frame_time_s;
  return pair;
}

absl::StatusOr<std::array<std::vector<Pose>, 2>> SourcePoses(
    const SourcePair& pair, const std::array<Skeleton, 2>& source_skeletons) {
  const RetargetOptions options{pair.scale_m_per_unit, 0, false};
  std::array<std::vector<Pose>, 2> poses;
  for (int i = 0; i < 2; ++i) {
    absl::StatusOr<RetargetedMotion> m =
        RetargetClip(pair.clip[i], pair.map[i], source_skeletons[i], options);
    if (!m.ok()) return m.status();
    poses[i] = std::move(m->poses);
  }
  const size_t frames = std::min(poses[0].size(), poses[1].size());
  for (auto& p : poses) p.resize(frames);
  if (frames == 0) return absl::InvalidArgumentError("the source clips have no frames");
  return poses;
}

absl::StatusOr<std::array<Skeleton, 2>> FitActorSkeletons(const SourcePair& pair,
                                                          const Skeleton& template_skeleton) {
  std::array<Skeleton, 2> out;
  for (int i = 0; i < 2; ++i) {
    absl::StatusOr<Skeleton> s = EstimateSkeletonFromBvh(pair.clip[i], pair.map[i],
                                                         pair.scale_m_per_unit, template_skeleton);
    if (!s.ok()) return s.status();
    out[i] = *std::move(s);
  }
  return out;
}

}  // namespace aura::client
