// A tiny skinned glTF character written by the tests themselves with tinygltf: a box skin
// x in [-0.15, 0.15], y in [0, 1.2], z in [-0.1, 0.1] (metres, Y up, facing +Z) with split
// vertices per face as exporters write them (24 corners, or 20 with the top face missing),
// on a full Mixamo-named skeleton (52 mapped joints plus an unmapped "mixamorig:SpineTwist"
// under Spine and an unmapped "Armature" root above Hips). Only two bones carry weight:
// corners with y < 0.6 follow Hips; upper corners are half Spine, half SpineTwist (which
// must fold into Spine, i.e. spine1).
#pragma once

#include <Eigen/Core>
#include <string>

#include "core/skeleton/joints.h"

namespace aura::testing {

struct TestCharacterSpec {
  bool open_top = true;       // leave out the top face: a 4-vertex hole
  bool skinned = true;        // false: mesh node without skin, JOINTS_0 or WEIGHTS_0
  bool binary = true;         // .glb, else .gltf with embedded buffers
  double root_scale = 1.0;    // e.g. 0.01: positions stored in centimetres under a scaled root
  bool face_minus_z = false;  // store the character turned 180 degrees about Y
};

// Rest positions of the test skeleton's canonical joints (metres, facing +Z).
Eigen::Vector3d TestJointPosition(int canonical_joint);

// Writes the character to `path`; returns "" or tinygltf's error.
std::string WriteTestCharacter(const std::string& path, const TestCharacterSpec& spec = {});

// A fresh temporary directory for one test.
std::string TempDir(const std::string& name);

}  // namespace aura::testing
