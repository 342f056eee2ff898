// Writing an authored scene: DIR/a.bvh and DIR/b.bvh (the canonical skeleton with each actor's
// bone lengths, metres; canonical_clip.h), optionally as a capture rig's joint positions too,
// and the summary as JSON.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "absl/status/status.h"
#include "core/motion/position_clip.h"
#include "core/scene/scene_author.h"

namespace aura::scene {

// Creates `dir` if needed. `skeletons`: the actors' rest skeletons (A then B).
// `positions`: also a.csv and b.csv, what a capture rig of that layout would record of the
// scene (position_clip.h), to exercise the joint-position input.
absl::Status WriteSceneClips(const AuthoredScene& scene,
                             const std::array<const Skeleton*, 2>& skeletons,
                             const std::string& dir, const PositionLayout* positions = nullptr);

// {kind, frames, fps, contact_phase_frames, contact_fraction, min_contact_distance_cm,
//  max_contact_distance_cm, max_penetration_cm, p95_penetration_cm, mean_ik_iterations,
//  author_seconds}.
nlohmann::json SummaryJson(const AuthoredScene& scene, const SceneSummary& summary);

}  // namespace aura::scene
