// Broad phase of paper section 5.1: "a broad-phase collision check is performed first between
// the internal bounding cylinders of a character and the external bounding cylinders of the
// other character". Only (skin part i, aura part j) pairs that pass go to the narrow phase.
//
// The test is conservative: each finite cylinder (radius r, axis segment [p0, p1]) lies
// inside the capsule with the same segment and radius, and two capsules overlap iff their
// segments are within r1 + r2 of each other. So a reported "no overlap" is exact, while a
// reported overlap may be a false positive near the cylinders' rims (the narrow phase is
// exact anyway). Cylinders hold the skin/aura only for poses like those ComputePartCylinders
// sampled (body_parts.h); outside that range the cylinders, not this test, can miss.
// The outer cylinder bounds the part's VERTICES, while the part's sub-mesh is its tets (by
// majority vote, body_parts.h): a border tet with a vertex of a neighbouring part can reach
// beyond outer[j] where that neighbour bends away, by at most one tet size minus the margin.
// A skin vertex of part i there is missed only if inner[i] overlaps no part of the capsule
// of outer[j]; CastIntegrationTest measures the loss against querying every part.
#pragma once

#include <Eigen/Core>
#include <array>

#include "core/aura/body_parts.h"
#include "core/skeleton/skeleton.h"

namespace aura {

// A capsule in the world frame: all points within radius_m of the segment [p0, p1] (metres).
struct Capsule {
  Eigen::Vector3d p0 = Eigen::Vector3d::Zero();
  Eigen::Vector3d p1 = Eigen::Vector3d::Zero();
  double radius_m = 0;
};

// A part without vertices gets radius 0 from ComputePartCylinders (which adds a positive
// margin to every other part): such a cylinder bounds nothing and overlaps nothing.
inline bool IsEmptyCylinder(const BoneCylinder& c) { return !(c.radius_m > 0); }

// The capsule that contains `cylinder` placed by `joints` (world frame).
Capsule CapsuleAroundCylinder(const BoneCylinder& cylinder, const JointTransforms& joints);

// Smallest distance between the segments [p0, p1] and [q0, q1] (metres); degenerate
// (point) segments are allowed. Ericson, Real-Time Collision Detection, section 5.1.9.
double SegmentSegmentDistance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                              const Eigen::Vector3d& q0, const Eigen::Vector3d& q1);

// True when the two capsules share a point (closed: touching counts).
bool CapsulesOverlap(const Capsule& a, const Capsule& b);

// A candidate for the narrow phase: the skin of part `skin_part` of one character against
// the aura sub-mesh `aura_part` of the other.
struct PartPair {
  int skin_part = 0;
  int aura_part = 0;
};

// Fixed capacity (all 16 x 16 pairs), so the broad phase never allocates.
struct PartPairs {
  std::array<PartPair, kNumBodyParts * kNumBodyParts> pairs;
  int count = 0;
  // Bit j of aura_parts_of[i] is set iff (i, j) is in `pairs`.
  std::array<uint16_t, kNumBodyParts> aura_parts_of{};
};

// All pairs (i, j) of non-empty cylinders such that skin_owner's inner[i] capsule overlaps
// aura_owner's outer[j] capsule, each placed by its owner's joints, in increasing (i, j) order.
// Allocation-free.
void BroadPhase(const PartCylinders& skin_owner, const JointTransforms& skin_owner_joints,
                const PartCylinders& aura_owner, const JointTransforms& aura_owner_joints,
                PartPairs* out);

}  // namespace aura
