// A small synthetic character for the IK tests, independent of the body model: the canonical
// 52-joint hierarchy with hand-laid joint positions, a few skin vertices around every bone
// with 1-3 LBS influences, and a thin aura (the skin plus pushed-out copies, 4 tets per bone).
#pragma once

#include <array>
#include <random>
#include <vector>

#include "core/common/types.h"
#include "core/ik/ik_types.h"
#include "core/skeleton/skeleton.h"
#include "core/skinning/skin_weights.h"

namespace aura::ik::testing {

struct TestCharacter {
  Skeleton skeleton;
  Vertices skin_rest;
  SkinWeights skin_weights;
  Vertices aura_rest;
  Tetrahedra aura_tets;
  SkinWeights aura_weights;
  // Skin vertices / tets around the bone that ends at each joint (4 each), for picking
  // constraints on a given body part (e.g. a finger).
  std::array<int, kNumJoints> first_vertex_of_bone;
  std::array<int, kNumJoints> first_tet_of_bone;

  IkCharacter View() const {
    return {skeleton, skin_rest, skin_weights, aura_rest, aura_tets, aura_weights};
  }
};

// scale: uniform size factor (1 = about 1.7 m tall).
TestCharacter MakeTestCharacter(double scale);

// Every joint rotated by a random rotation of angle <= amplitude (radians); root moved by up
// to `amplitude` x 0.1 m from `root`.
Pose RandomPose(std::mt19937* rng, const Eigen::Vector3d& root, double amplitude);

// `count` constraints with random characters, vertices, tets, barycentrics and weights.
std::vector<InteractionConstraint> RandomConstraints(const TestCharacter& a,
                                                     const TestCharacter& b, int count,
                                                     std::mt19937* rng);

// Targets of a character from a "source" pose on its own skeleton: directions, joint angles,
// root, and the four foot joints as contact targets.
CharacterTargets TargetsFromPose(const Skeleton& skeleton, const Pose& pose,
                                 const DirectionOptions& options);

}  // namespace aura::ik::testing
