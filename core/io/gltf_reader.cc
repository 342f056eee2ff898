#include "core/io/gltf_reader.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <fstream>
#include <functional>

#include "core/io/gltf_accessor.h"

namespace aura {
namespace {

// Textures are irrelevant to a skin; skipping their decoding keeps imports fast.
bool SkipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int,
               const unsigned char*, int, void*) {
  return true;
}

bool IsTriangles(const tinygltf::Primitive& p) {
  return p.mode == TINYGLTF_MODE_TRIANGLES || p.mode == -1;
}

absl::Status Fail(ImportFailure failure, const std::string& path, const std::string& msg) {
  return ImportError(failure, path, msg);
}

// The skin's joint names and, per joint, its nearest ancestor that is a joint of the skin.
absl::Status ReadJoints(const tinygltf::Model& model, const tinygltf::Skin& skin,
                        const std::vector<int>& node_parent, const std::string& path,
                        GltfSkinnedMesh* out) {
  const int num_nodes = static_cast<int>(model.nodes.size());
  const int num_joints = static_cast<int>(skin.joints.size());
  std::vector<int> joint_of_node(num_nodes, -1);
  for (int j = 0; j < num_joints; ++j) {
    const int n = skin.joints[j];
    if (n < 0 || n >= num_nodes) return Fail(ImportFailure::kInvalidFile, path, "bad skin joint");
    joint_of_node[n] = j;
    out->joint_names.push_back(model.nodes[n].name);
  }
  for (int j = 0; j < num_joints; ++j) {
    int a = node_parent[skin.joints[j]];
    while (a >= 0 && joint_of_node[a] < 0) a = node_parent[a];
    out->joint_parents.push_back(a >= 0 ? joint_of_node[a] : -1);
  }
  return absl::OkStatus();
}

// Inverse bind matrices, one per joint (identity when absent, per the specification).
absl::StatusOr<std::vector<Eigen::Matrix4d>> ReadInverseBindMatrices(const tinygltf::Model& model,
                                                                     const tinygltf::Skin& skin,
                                                                     const std::string& path) {
  const int num_joints = static_cast<int>(skin.joints.size());
  std::vector<Eigen::Matrix4d> bind_from_joint_inv(num_joints, Eigen::Matrix4d::Identity());
  if (skin.inverseBindMatrices < 0) return bind_from_joint_inv;
  std::vector<double> m;
  int comps = 0;
  const std::string e = ReadAccessor(model, skin.inverseBindMatrices, &m, &comps);
  if (!e.empty()) return Fail(ImportFailure::kInvalidFile, path, "inverse bind matrices: " + e);
  if (comps != 16 || m.size() < static_cast<size_t>(16 * num_joints)) {
    return Fail(ImportFailure::kInvalidFile, path,
                "inverse bind matrices: need one MAT4 per joint");
  }
  for (int j = 0; j < num_joints; ++j) {
    bind_from_joint_inv[j] = Eigen::Map<const Eigen::Matrix4d>(&m[16 * j]);  // column-major
  }
  return bind_from_joint_inv;
}

// The triangle primitives of a mesh, concatenated, in bind space as stored.
struct BindPrimitives {
  std::vector<std::array<double, 3>> P;
  std::vector<std::array<int, 3>> F;
  std::vector<std::vector<double>> J, W;  // per vertex, 4 per influence set
};

absl::Status ReadPrimitives(const tinygltf::Model& model, const tinygltf::Node& node,
                            int num_joints, const std::string& path, BindPrimitives* out,
                            std::vector<std::string>* warnings) {
  std::vector<double> pos, idx, jnt, wgt;
  std::vector<std::array<double, 3>>& P = out->P;
  std::vector<std::vector<double>>&J = out->J, &W = out->W;
  int comps = 0;
  for (const tinygltf::Primitive& prim : model.meshes[node.mesh].primitives) {
    if (!IsTriangles(prim)) {
      warnings->push_back("skipped a non-triangle primitive (mode " + std::to_string(prim.mode) +
                          ")");
      continue;
    }
    const auto attr = [&](const std::string& name) {
      const auto it = prim.attributes.find(name);
      return it == prim.attributes.end() ? -1 : it->second;
    };
    if (attr("POSITION") < 0)
      return Fail(ImportFailure::kInvalidFile, path, "primitive without POSITION");
    if (attr("JOINTS_0") < 0 || attr("WEIGHTS_0") < 0) {
      return Fail(ImportFailure::kNoSkin, path,
                  "mesh '" + node.name +
                      "' has no JOINTS_0/WEIGHTS_0 skin weights; "
                      "export with skinning enabled");
    }
    std::string e = ReadAccessor(model, attr("POSITION"), &pos, &comps);
    if (e.empty() && comps != 3) e = "POSITION is not VEC3";
    if (!e.empty()) return Fail(ImportFailure::kInvalidFile, path, e);
    const size_t base = P.size(), count = pos.size() / 3;
    for (size_t v = 0; v < count; ++v) P.push_back({pos[3 * v], pos[3 * v + 1], pos[3 * v + 2]});
    J.resize(P.size());
    W.resize(P.size());
    for (int set = 0; attr("JOINTS_" + std::to_string(set)) >= 0; ++set) {
      int cj = 0, cw = 0;
      e = ReadAccessor(model, attr("JOINTS_" + std::to_string(set)), &jnt, &cj);
      if (e.empty()) e = ReadAccessor(model, attr("WEIGHTS_" + std::to_string(set)), &wgt, &cw);
      if (e.empty() && (cj != 4 || cw != 4 || jnt.size() != 4 * count || wgt.size() != 4 * count)) {
        e = "JOINTS_/WEIGHTS_ must be VEC4 with one element per vertex";
      }
      if (!e.empty()) return Fail(ImportFailure::kInvalidFile, path, e);
      for (size_t v = 0; v < count; ++v) {
        for (int k = 0; k < 4; ++k) {
          if (wgt[4 * v + k] > 0 && jnt[4 * v + k] >= num_joints) {
            return Fail(ImportFailure::kInvalidFile, path,
                        "JOINTS_" + std::to_string(set) + " refers to a joint the skin lacks");
          }
          J[base + v].push_back(jnt[4 * v + k]);
          W[base + v].push_back(wgt[4 * v + k]);
        }
      }
    }
    if (prim.indices >= 0) {
      e = ReadAccessor(model, prim.indices, &idx, &comps);
      if (!e.empty()) return Fail(ImportFailure::kInvalidFile, path, "indices: " + e);
    } else {
      idx.resize(count);
      for (size_t v = 0; v < count; ++v) idx[v] = static_cast<double>(v);
    }
    for (size_t t = 0; t + 2 < idx.size(); t += 3) {
      std::array<int, 3> f;
      for (int c = 0; c < 3; ++c) {
        if (idx[t + c] < 0 || idx[t + c] >= count) {
          return Fail(ImportFailure::kInvalidFile, path, "triangle index out of range");
        }
        f[c] = static_cast<int>(base + static_cast<size_t>(idx[t + c]));
      }
      out->F.push_back(f);
    }
  }
  if (out->F.empty()) return Fail(ImportFailure::kNoSkin, path, "skinned mesh has no triangles");
  return absl::OkStatus();
}

// Influence matrices, padded to the widest vertex; returns each joint's summed weight.
std::vector<double> FillInfluences(const BindPrimitives& prims, int num_joints,
                                   GltfSkinnedMesh* out) {
  const auto& J = prims.J;
  const auto& W = prims.W;
  size_t width = 0;
  for (const auto& j : J) width = std::max(width, j.size());
  out->influence_joints = Eigen::MatrixXi::Zero(prims.P.size(), width);
  out->influence_weights = Eigen::MatrixXd::Zero(prims.P.size(), width);
  std::vector<double> joint_weight(num_joints, 0.0);
  for (size_t v = 0; v < prims.P.size(); ++v) {
    for (size_t k = 0; k < J[v].size(); ++k) {
      out->influence_joints(v, k) = static_cast<int>(J[v][k]);
      out->influence_weights(v, k) = W[v][k];
      if (W[v][k] > 0) joint_weight[static_cast<int>(J[v][k])] += W[v][k];
    }
  }
  return joint_weight;
}

// world_from_bind: G_j * IBM_j, which agrees over all weighted joints in the bind pose; else
// the mesh node's world transform, with a warning.
void SetWorldFromBind(const tinygltf::Model& model, const tinygltf::Node& node,
                      const tinygltf::Skin& skin, const std::vector<Eigen::Matrix4d>& world,
                      const std::vector<Eigen::Matrix4d>& bind_from_joint_inv,
                      const std::vector<double>& joint_weight, GltfSkinnedMesh* out) {
  const int num_joints = static_cast<int>(skin.joints.size());
  int ref = 0;
  for (int j = 0; j < num_joints; ++j) ref = joint_weight[j] > joint_weight[ref] ? j : ref;
  Eigen::Matrix4d M = world[skin.joints[ref]] * bind_from_joint_inv[ref];
  double worst = 0;
  for (int j = 0; j < num_joints; ++j) {
    if (joint_weight[j] <= 0) continue;
    const Eigen::Matrix4d Mj = world[skin.joints[j]] * bind_from_joint_inv[j];
    worst = std::max(worst, (Mj - M).cwiseAbs().maxCoeff() / (1 + M.cwiseAbs().maxCoeff()));
  }
  if (worst > 1e-4) {
    out->warnings.push_back(
        "the file's node pose is not its bind pose; placed the bind-pose "
        "mesh with the mesh node's world transform");
    const int mesh_index = static_cast<int>(&node - &model.nodes[0]);
    M = world[mesh_index];
  }
  out->world_from_bind.matrix() = M;
}

// Bone heads in the world frame: MakeHuman's head_m extras if every joint has them, else the
// joint origins given by the inverse bind matrices.
void PlaceJointHeads(const tinygltf::Model& model, const tinygltf::Skin& skin,
                     const std::vector<Eigen::Matrix4d>& bind_from_joint_inv,
                     GltfSkinnedMesh* out) {
  const int num_joints = static_cast<int>(skin.joints.size());
  bool all_head_m = true;
  for (int j = 0; j < num_joints; ++j) {
    const tinygltf::Value& x = model.nodes[skin.joints[j]].extras;
    all_head_m = all_head_m && x.Has("head_m") && x.Get("head_m").ArrayLen() == 3;
  }
  out->joint_head_source = all_head_m ? "head_m extras" : "inverse bind matrices";
  for (int j = 0; j < num_joints; ++j) {
    Eigen::Vector3d head;
    if (all_head_m) {
      const tinygltf::Value& h = model.nodes[skin.joints[j]].extras.Get("head_m");
      for (int c = 0; c < 3; ++c) head[c] = h.Get(c).GetNumberAsDouble();
    } else {
      head = bind_from_joint_inv[j].inverse().col(3).head<3>();
    }
    out->joint_heads.push_back(out->world_from_bind * head);
  }
}

// The triangles, their vertices moved to the world frame.
void PlaceMesh(const BindPrimitives& prims, GltfSkinnedMesh* out) {
  out->mesh.V.resize(static_cast<Eigen::Index>(prims.P.size()), 3);
  for (size_t v = 0; v < prims.P.size(); ++v) {
    const auto& p = prims.P[v];
    out->mesh.V.row(v) = (out->world_from_bind * Eigen::Vector3d(p[0], p[1], p[2])).transpose();
  }
  out->mesh.F.resize(static_cast<Eigen::Index>(prims.F.size()), 3);
  for (size_t f = 0; f < prims.F.size(); ++f) {
    out->mesh.F.row(f) << prims.F[f][0], prims.F[f][1], prims.F[f][2];
  }
}

// Joints, bind pose, triangles and influences of `node`'s skinned mesh.
absl::StatusOr<GltfSkinnedMesh> ReadSkinAndMesh(const tinygltf::Model& model,
                                                const tinygltf::Node& node,
                                                const tinygltf::Skin& skin,
                                                const std::vector<Eigen::Matrix4d>& world,
                                                const std::vector<int>& node_parent,
                                                const std::string& path, GltfSkinnedMesh out) {
  const int num_joints = static_cast<int>(skin.joints.size());
  if (absl::Status s = ReadJoints(model, skin, node_parent, path, &out); !s.ok()) return s;
  absl::StatusOr<std::vector<Eigen::Matrix4d>> bind_from_joint_inv =
      ReadInverseBindMatrices(model, skin, path);
  if (!bind_from_joint_inv.ok()) return bind_from_joint_inv.status();
  BindPrimitives prims;
  if (absl::Status s = ReadPrimitives(model, node, num_joints, path, &prims, &out.warnings);
      !s.ok()) {
    return s;
  }
  const std::vector<double> joint_weight = FillInfluences(prims, num_joints, &out);
  SetWorldFromBind(model, node, skin, world, *bind_from_joint_inv, joint_weight, &out);
  PlaceJointHeads(model, skin, *bind_from_joint_inv, &out);
  PlaceMesh(prims, &out);
  return out;
}

}  // namespace

absl::StatusOr<GltfSkinnedMesh> ReadGltfSkinnedMesh(const std::string& path,
                                                    const std::string& mesh_node) {
  const auto fail = [&](ImportFailure failure, const std::string& msg) {
    return ImportError(failure, path, msg);
  };
  std::ifstream probe(path, std::ios::binary);
  if (!probe) return fail(ImportFailure::kNotFound, "cannot open file");
  char magic[4] = {};
  probe.read(magic, 4);
  const bool binary = probe.gcount() == 4 && std::memcmp(magic, "glTF", 4) == 0;
  probe.close();

  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(&SkipImage, nullptr);
  std::string err, warn;
  bool loaded = false;
  try {  // TinyGLTF's JSON parser throws on some malformed files
    loaded = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                    : loader.LoadASCIIFromFile(&model, &err, &warn, path);
  } catch (const std::exception& e) {
    return fail(ImportFailure::kInvalidFile, std::string("import failed: ") + e.what());
  }
  if (!loaded) {
    return fail(ImportFailure::kInvalidFile,
                std::string("not a readable glTF 2.0 file (") + (binary ? ".glb" : "JSON") +
                    " parser: " + (err.empty() ? "unknown error" : err) + ")");
  }
  GltfSkinnedMesh out;
  if (!warn.empty()) out.warnings.push_back("glTF loader: " + warn);

  // Node hierarchy and world transforms in the file's node pose.
  const int num_nodes = static_cast<int>(model.nodes.size());
  std::vector<int> node_parent(num_nodes, -1);
  for (int i = 0; i < num_nodes; ++i) {
    for (int c : model.nodes[i].children) {
      if (c < 0 || c >= num_nodes || node_parent[c] != -1 || c == i) {
        return fail(ImportFailure::kInvalidFile, "node hierarchy is not a tree");
      }
      node_parent[c] = i;
    }
  }
  std::vector<Eigen::Matrix4d> world(num_nodes);
  std::vector<int> state(num_nodes, 0);  // 0 new, 1 on the stack, 2 done
  std::function<bool(int)> compute = [&](int i) {
    if (state[i] == 2) return true;
    if (state[i] == 1) return false;  // cycle
    state[i] = 1;
    const int p = node_parent[i];
    if (p >= 0 && !compute(p)) return false;
    world[i] = (p >= 0 ? world[p] : Eigen::Matrix4d::Identity()) * LocalFromNode(model.nodes[i]);
    state[i] = 2;
    return true;
  };
  for (int i = 0; i < num_nodes; ++i) {
    if (!compute(i)) return fail(ImportFailure::kInvalidFile, "node hierarchy has a cycle");
  }

  // The skinned mesh node: named, or the one with most vertices.
  int chosen = -1;
  size_t chosen_vertices = 0;
  std::vector<std::string> others;
  for (int i = 0; i < num_nodes; ++i) {
    const tinygltf::Node& n = model.nodes[i];
    if (n.mesh < 0 || n.mesh >= static_cast<int>(model.meshes.size()) || n.skin < 0 ||
        n.skin >= static_cast<int>(model.skins.size())) {
      continue;
    }
    size_t count = 0;
    for (const tinygltf::Primitive& p : model.meshes[n.mesh].primitives) {
      const auto it = p.attributes.find("POSITION");
      if (IsTriangles(p) && it != p.attributes.end() && it->second >= 0 &&
          it->second < static_cast<int>(model.accessors.size())) {
        count += model.accessors[it->second].count;
      }
    }
    const bool named = !mesh_node.empty() && n.name == mesh_node;
    if (named || (mesh_node.empty() && count > chosen_vertices)) {
      if (chosen >= 0) others.push_back(model.nodes[chosen].name);
      chosen = i;
      chosen_vertices = count;
      if (named) break;
    } else {
      others.push_back(n.name);
    }
  }
  if (chosen < 0) {
    return fail(ImportFailure::kNoSkin,
                mesh_node.empty() ? "no skinned triangle mesh (no node with both a mesh and a "
                                    "skin); export the character with its armature and weights"
                                  : "no skinned mesh node named '" + mesh_node + "'");
  }
  for (const std::string& o : others) out.warnings.push_back("ignored skinned mesh '" + o + "'");
  const tinygltf::Node& node = model.nodes[chosen];
  const tinygltf::Skin& skin = model.skins[node.skin];
  out.mesh_name = node.name;
  const int num_joints = static_cast<int>(skin.joints.size());
  if (num_joints == 0) return fail(ImportFailure::kNoSkin, "the skin has no joints");
  return ReadSkinAndMesh(model, node, skin, world, node_parent, path, std::move(out));
}

}  // namespace aura
