#include "core/motion/skeleton_from_positions.h"

#include <algorithm>
#include <array>
#include <vector>

#include "absl/strings/str_cat.h"

namespace aura {

absl::StatusOr<Skeleton> EstimateSkeletonFromPositions(const PositionLayout& layout,
                                                       const Skeleton& template_skeleton,
                                                       std::span<const JointPositionFrame> frames,
                                                       int num_frames) {
  const int rig_joints = static_cast<int>(layout.joint_names.size());
  // Rig joint observing each canonical joint (the first one listed).
  std::array<int, kNumJoints> rig_of;
  rig_of.fill(-1);
  for (int i = 0; i < rig_joints; ++i) {
    const int c = layout.canonical[i];
    if (c >= 0 && rig_of[c] < 0) rig_of[c] = i;
  }
  const size_t n = std::min(frames.size(), static_cast<size_t>(std::max(num_frames, 0)));
  for (size_t f = 0; f < n; ++f) {
    if (frames[f].rows() != rig_joints) {
      return absl::InvalidArgumentError(absl::StrCat("frame ", f, " has ", frames[f].rows(),
                                                     " joints, layout '", layout.name, "' ",
                                                     rig_joints));
    }
  }
  std::array<double, kNumJoints> scale;
  scale.fill(-1.0);
  std::vector<double> lengths;
  std::vector<double> all_scales;
  for (int j = 1; j < kNumJoints; ++j) {
    if (rig_of[j] < 0) continue;
    int a = kJointParents[j];
    while (a >= 0 && rig_of[a] < 0) a = kJointParents[a];
    if (a < 0) continue;
    lengths.clear();
    for (size_t f = 0; f < n; ++f) {
      const Eigen::RowVector3d d = frames[f].row(rig_of[j]) - frames[f].row(rig_of[a]);
      if (d.allFinite()) lengths.push_back(d.norm());
    }
    const double rest =
        (template_skeleton.rest_positions.row(j) - template_skeleton.rest_positions.row(a)).norm();
    if (lengths.empty() || !(rest > 0)) continue;
    std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
    const double s = lengths[lengths.size() / 2] / rest;
    all_scales.push_back(s);
    for (int k = j; k != a; k = kJointParents[k]) {
      if (scale[k] < 0) scale[k] = s;
    }
  }
  if (all_scales.empty()) {
    return absl::InvalidArgumentError("no bone of the layout was observed in the first frames");
  }
  std::nth_element(all_scales.begin(), all_scales.begin() + all_scales.size() / 2,
                   all_scales.end());
  const double overall = all_scales[all_scales.size() / 2];

  Skeleton out;
  out.rest_positions.row(kPelvis) = template_skeleton.rest_positions.row(kPelvis);
  for (int j = 1; j < kNumJoints; ++j) {
    const int p = kJointParents[j];
    if (scale[j] < 0) scale[j] = p == kPelvis ? overall : scale[p];
    out.rest_positions.row(j) =
        out.rest_positions.row(p) + scale[j] * template_skeleton.RestOffset(j).transpose();
  }
  // Keep the template's lowest joint height (feet on the floor), scaled with the legs.
  const double template_floor = template_skeleton.rest_positions.col(1).minCoeff();
  out.rest_positions.col(1).array() +=
      template_floor * overall - out.rest_positions.col(1).minCoeff();
  return out;
}

}  // namespace aura
