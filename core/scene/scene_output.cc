#include "core/scene/scene_output.h"

#include <filesystem>
#include <system_error>

#include "core/motion/canonical_clip.h"

namespace aura::scene {

absl::Status WriteSceneClips(const AuthoredScene& scene,
                             const std::array<const Skeleton*, 2>& skeletons,
                             const std::string& dir, const PositionLayout* positions) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return absl::InvalidArgumentError("cannot create " + dir + ": " + ec.message());
  const char* stems[2] = {"a", "b"};
  for (int i = 0; i < 2; ++i) {
    const BvhClip clip = MakeCanonicalClip(*skeletons[i], scene.poses[i], scene.frame_time_s);
    const std::filesystem::path stem = std::filesystem::path(dir) / stems[i];
    const absl::Status status = WriteBvhFile(clip, stem.string() + ".bvh");
    if (!status.ok()) return status;
    if (!positions) continue;
    const PositionClip rig =
        PositionClipFromPoses(*positions, *skeletons[i], scene.poses[i], scene.frame_time_s);
    const absl::Status rig_status = WritePositionCsv(rig, stem.string() + ".csv");
    if (!rig_status.ok()) return rig_status;
  }
  return absl::OkStatus();
}

nlohmann::json SummaryJson(const AuthoredScene& scene, const SceneSummary& s) {
  auto cm = [](double m) { return std::round(m * 1e5) / 1e3; };  // 0.01 mm resolution
  return {{"kind", std::string(SceneKindName(scene.kind))},
          {"frames", s.frames},
          {"fps", 1 / scene.frame_time_s},
          {"contact_phase_frames", s.contact_phase_frames},
          {"contact_fraction", s.contact_fraction},
          {"min_contact_distance_cm", cm(s.min_contact_distance_m)},
          {"max_contact_distance_cm", cm(s.max_contact_distance_m)},
          {"max_penetration_cm", cm(s.max_penetration_m)},
          {"p95_penetration_cm", cm(s.p95_penetration_m)},
          {"mean_ik_iterations", s.mean_ik_iterations},
          {"author_seconds", s.author_seconds}};
}

}  // namespace aura::scene
