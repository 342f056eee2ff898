// Plausibility of a source skeleton description's proportions, checked when a session opens
// and before any body is built from it: building a source body and its aura fit costs
// 0.6-7 s of CPU, and a degenerate skeleton (zero bones, every joint at one point, 10 m
// bones) would pass the range checks and fail only then, late and without naming the field.
// This check costs microseconds.
//
// The rule, on the main segments of kMainSegments (trunk, neck to head, thighs, shins, upper
// arms, forearms), each a chain of canonical bones between two joints that every layout
// observes. A segment's length is the sum of its bones (bone_lengths_m) or of the distances
// between its consecutive observed joints (rest_joint_positions; CANONICAL_52 observes them
// all, the capture layouts those of capture_layouts.h).
//  1. No zero-length bone on a main segment: the body's limbs and spine are built around
//     these bones, and a zero one has no direction. (All joints at the origin fail here.)
//  2. The stature the segments imply, H = (trunk + neck-to-head + mean leg) / 0.82, lies in
//     [0.5, 2.5] m, the range aura-retarget's and aura-client's --source-height accept
//     (a toddler to beyond the tallest adults). 0.82 is the fraction of stature those chains
//     take in the Drillis & Contini proportions of the built-in bodies (core/body/
//     proportions.cc: pelvis 0.545 H to head joint 0.895 H, hip 0.515 H to ankle 0.045 H);
//     the rest is hip-to-pelvis offset, ankle height and the head above its joint.
//  3. Each segment's share of H lies within a factor 2.5 either way of its Drillis & Contini
//     share (kMainSegments' fraction_of_stature). Proportions vary with age (a small child's
//     legs are ~0.7 of the adult share, its head ~2x) and rigs place joints differently (a
//     Kinect's neck and spine, a BVH's spine); a factor 2.5 admits all of that and rejects
//     a limb as long as a body or a trunk of zero length. Since H is derived from the same
//     segments, a uniformly scaled skeleton is caught by rule 2 only.
//  4. Left and right counterparts (thigh, shin, upper arm, forearm) within a factor 1.5 of
//     each other: real asymmetry is a few percent; beyond 1.5 it is a mislabelled or broken
//     description.
// Fingers, feet, collars and hip offsets are not checked: the template fills the fingers of
// the capture layouts, and their proportions vary too much between rigs to bound usefully.
#pragma once

#include <array>
#include <string_view>

#include "absl/status/status.h"
#include "core/skeleton/joints.h"
#include "server/retarget_engine.h"

namespace aura::server {

// A main segment: the canonical chain from joint `from` down to its descendant `to`.
struct MainSegment {
  std::string_view name;
  int from, to;
  double fraction_of_stature;  // its length / stature in the built-in bodies' proportions
  int counterpart;             // index in kMainSegments of the other side's, -1 on the midline
};

inline constexpr std::array<MainSegment, 10> kMainSegments = {{
    {"trunk", kPelvis, kNeck, 0.290, -1},
    {"neck to head", kNeck, kHead, 0.060, -1},
    {"left thigh", kLeftHip, kLeftKnee, 0.230, 3},
    {"right thigh", kRightHip, kRightKnee, 0.230, 2},
    {"left shin", kLeftKnee, kLeftAnkle, 0.240, 5},
    {"right shin", kRightKnee, kRightAnkle, 0.240, 4},
    {"left upper arm", kLeftShoulder, kLeftElbow, 0.186, 7},
    {"right upper arm", kRightShoulder, kRightElbow, 0.186, 6},
    {"left forearm", kLeftElbow, kLeftWrist, 0.146, 9},
    {"right forearm", kRightElbow, kRightWrist, 0.146, 8},
}};

inline constexpr double kMinStatureM = 0.5;
inline constexpr double kMaxStatureM = 2.5;
inline constexpr double kChainStatureFraction = 0.82;  // trunk + neck to head + leg, of H
inline constexpr double kMaxShareFactor = 2.5;         // segment share vs its fraction
inline constexpr double kMaxSideFactor = 1.5;          // left vs right counterpart

// Checks `spec` (already range-checked by DecodeSession) by the rule above. `field` is the
// description's field path (e.g. "session.source_a.skeleton"); an INVALID_ARGUMENT names
// `field`.bone_lengths_m[j] or `field`.rest_joint_positions[i] and what is implausible.
absl::Status CheckSkeletonPlausible(const SourceSkeletonSpec& spec, std::string_view field);

}  // namespace aura::server
