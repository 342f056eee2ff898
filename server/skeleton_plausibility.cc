#include "server/skeleton_plausibility.h"

#include <algorithm>
#include <string>

#include "absl/strings/str_format.h"
#include "core/motion/capture_layouts.h"

namespace aura::server {
namespace {

constexpr int kNumSegments = static_cast<int>(kMainSegments.size());

// How the description is indexed and named: by canonical joint (bone_lengths_m and
// CANONICAL_52 positions) or by a capture layout's own joints.
struct Indexing {
  std::string_view list;             // "bone_lengths_m" or "rest_joint_positions"
  const PositionLayout* layout;      // null: canonical
  std::array<int, kNumJoints> slot;  // entry of each canonical joint, -1: not observed

  std::string Field(std::string_view field, int joint) const {
    const int i = slot[joint];
    return absl::StrFormat("%s.%s[%d] (%s)", field, list, i,
                           layout ? std::string_view(layout->joint_names[i]) : kJointNames[joint]);
  }
};

Indexing IndexingOf(const SourceSkeletonSpec& spec) {
  Indexing ix{spec.bone_lengths ? "bone_lengths_m" : "rest_joint_positions", nullptr, {}};
  for (int j = 0; j < kNumJoints; ++j) ix.slot[j] = j;
  if (spec.bone_lengths || spec.layout == JointLayout::kCanonical52) return ix;
  ix.layout = spec.layout == JointLayout::kKinectV2_25 ? &KinectV2Layout() : &AzureKinectLayout();
  ix.slot.fill(-1);
  for (int i = static_cast<int>(ix.layout->canonical.size()) - 1; i >= 0; --i) {
    if (ix.layout->canonical[i] >= 0) ix.slot[ix.layout->canonical[i]] = i;  // first listed
  }
  return ix;
}

}  // namespace

absl::Status CheckSkeletonPlausible(const SourceSkeletonSpec& spec, std::string_view field) {
  const Indexing ix = IndexingOf(spec);
  // Rule 1, and the segments' lengths: links from `to` up the parents to `from`, between
  // consecutive observed joints (every bone when the lengths are given).
  std::array<double, kNumSegments> length_m{};
  for (int s = 0; s < kNumSegments; ++s) {
    const MainSegment& seg = kMainSegments[s];
    for (int child = seg.to; child != seg.from;) {
      int parent = kJointParents[child];
      while (parent != seg.from && ix.slot[parent] < 0) parent = kJointParents[parent];
      double link_m;
      if (spec.bone_lengths) {
        link_m = (*spec.bone_lengths)[child];  // parent == kJointParents[child] here
      } else {
        link_m =
            (spec.rest_positions[ix.slot[child]] - spec.rest_positions[ix.slot[parent]]).norm();
      }
      if (!(link_m > 0)) {
        return absl::InvalidArgumentError(
            spec.bone_lengths
                ? absl::StrFormat("%s: 0 m, but every bone of the %s needs a length",
                                  ix.Field(field, child), seg.name)
                : absl::StrFormat("%s: at the same point as %s[%d], a zero-length bone in the %s",
                                  ix.Field(field, child), ix.list, ix.slot[parent], seg.name));
      }
      length_m[s] += link_m;
      child = parent;
    }
  }

  // Rule 2: the implied stature.
  const double leg_m = (length_m[2] + length_m[3] + length_m[4] + length_m[5]) / 2;
  const double stature_m = (length_m[0] + length_m[1] + leg_m) / kChainStatureFraction;
  if (!(stature_m >= kMinStatureM && stature_m <= kMaxStatureM)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "%s.%s: a stature of %.3g m implied (trunk %.3g m, neck to head %.3g m, leg %.3g m), "
        "outside the human %.1f..%.1f m",
        field, ix.list, stature_m, length_m[0], length_m[1], leg_m, kMinStatureM, kMaxStatureM));
  }

  // Rule 4: left against right.
  for (int s = 0; s < kNumSegments; ++s) {
    const int c = kMainSegments[s].counterpart;
    if (c < s) continue;  // midline, or the pair was checked from the other side
    const int longer = length_m[s] >= length_m[c] ? s : c, shorter = s + c - longer;
    const double factor = length_m[longer] / length_m[shorter];
    if (factor > kMaxSideFactor) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "%s: the %s (%.3g m) is %.2f times the %s (%.3g m); counterparts differ by at most "
          "a factor %.1f",
          ix.Field(field, kMainSegments[longer].to), kMainSegments[longer].name, length_m[longer],
          factor, kMainSegments[shorter].name, length_m[shorter], kMaxSideFactor));
    }
  }

  // Rule 3: each segment's share of the stature.
  for (int s = 0; s < kNumSegments; ++s) {
    const MainSegment& seg = kMainSegments[s];
    const double share = length_m[s] / stature_m;
    const double lo = seg.fraction_of_stature / kMaxShareFactor;
    const double hi = seg.fraction_of_stature * kMaxShareFactor;
    if (!(share >= lo && share <= hi)) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "%s: the %s is %.3g m, %.3f of the %.3g m stature the skeleton implies; a human's "
          "is %.3f..%.3f of it",
          ix.Field(field, seg.to), seg.name, length_m[s], share, stature_m, lo, hi));
    }
  }
  return absl::OkStatus();
}

}  // namespace aura::server
