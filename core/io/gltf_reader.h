// Reading the skinned mesh of a glTF 2.0 file (.glb or .gltf) into plain arrays, before any
// mapping or repair. Internal to the io area; the public entry point is gltf_import.h.
//
// Frames: glTF's world is metres, +Y up; characters are conventionally exported facing +Z.
// Vertices and bone heads are returned in that world frame at the bind pose:
//   x_world = world_from_bind * x_bind, with world_from_bind = G_j * IBM_j,
// G_j the world transform of joint node j in the file's node pose and IBM_j its inverse bind
// matrix. For a file saved in its bind pose this product is the same for every joint: it is
// the scene root's transform (a Z-up centimetre export's rotation and 0.01 scale, say), so
// applying it converts units and axes. If the joints disagree (a file saved posed), the mesh
// node's world transform is used instead and a warning says so.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/common/types.h"
#include "core/io/import_status.h"

namespace aura {

struct GltfSkinnedMesh {
  std::string mesh_name;  // glTF name of the mesh node read
  // One entry per joint of the skin, in skins[k].joints order (what JOINTS_n index).
  std::vector<std::string> joint_names;
  std::vector<int> joint_parents;            // nearest ancestor that is a joint of the skin, or -1
  std::vector<Eigen::Vector3d> joint_heads;  // bind pose, world frame, metres
  std::string joint_head_source;             // "head_m extras" or "inverse bind matrices"
  TriMesh mesh;  // all triangle primitives concatenated, bind pose, world frame, unwelded
  // #V x 4n source influences (JOINTS_0..n-1, WEIGHTS_0..n-1), weights as stored.
  Eigen::MatrixXi influence_joints;
  Eigen::MatrixXd influence_weights;
  Eigen::Affine3d world_from_bind = Eigen::Affine3d::Identity();
  std::vector<std::string> warnings;
};

// mesh_node: name of the skinned mesh node to read; "" picks the one with most vertices.
// Errors (import_status.h): kNotFound (unreadable), kInvalidFile (not glTF, out-of-range
// accessors), kNoSkin (no skinned triangle mesh, or no JOINTS_0/WEIGHTS_0).
absl::StatusOr<GltfSkinnedMesh> ReadGltfSkinnedMesh(const std::string& path,
                                                    const std::string& mesh_node);

}  // namespace aura
