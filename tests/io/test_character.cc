#include "tests/io/test_character.h"

#include <tiny_gltf.h>

#include <cstring>
#include <filesystem>
#include <map>
#include <string_view>
#include <vector>

#include "core/skeleton/joint_map.h"

namespace aura::testing {
namespace {

// Offset of each canonical joint from its parent, left side; right mirrors x.
Eigen::Vector3d Offset(int j) {
  switch (j) {
    case kPelvis:
      return {0, 0.9, 0};
    case kLeftHip:
      return {0.1, -0.1, 0};
    case kLeftKnee:
    case kLeftAnkle:
      return {0, -0.38, 0};
    case kLeftFoot:
      return {0, -0.05, 0.12};
    case kSpine1:
      return {0, 0.1, 0};
    case kSpine2:
      return {0, 0.12, 0};
    case kSpine3:
      return {0, 0.06, 0};
    case kNeck:
      return {0, 0.2, 0};
    case kHead:
      return {0, 0.1, 0};
    case kLeftCollar:
      return {0.07, 0.12, 0};
    case kLeftShoulder:
      return {0.1, 0, 0};
    case kLeftElbow:
    case kLeftWrist:
      return {0.25, 0, 0};
    default:
      break;
  }
  const int hand = j >= kRightIndex1 ? j - kRightIndex1 : j - kLeftIndex1;
  if (hand % 3 != 0) return {0.03, 0, 0};
  const double z[5] = {0.02, 0, -0.04, -0.02, 0.04};  // index, middle, pinky, ring, thumb
  return {0.08, 0, z[hand / 3]};
}

template <class T>
int AddAccessor(tinygltf::Model* m, const std::vector<T>& data, int component, int type, int count,
                int target) {
  tinygltf::Buffer& buffer = m->buffers[0];
  const size_t offset = buffer.data.size();
  buffer.data.resize(offset + data.size() * sizeof(T));
  std::memcpy(buffer.data.data() + offset, data.data(), data.size() * sizeof(T));
  buffer.data.resize((buffer.data.size() + 3) & ~size_t{3});  // keep 4-byte alignment
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = offset;
  view.byteLength = data.size() * sizeof(T);
  view.target = target;
  m->bufferViews.push_back(view);
  tinygltf::Accessor a;
  a.bufferView = static_cast<int>(m->bufferViews.size()) - 1;
  a.componentType = component;
  a.type = type;
  a.count = count;
  m->accessors.push_back(a);
  return static_cast<int>(m->accessors.size()) - 1;
}

}  // namespace

Eigen::Vector3d TestJointPosition(int j) {
  const bool right = std::string_view(kJointNames[j]).starts_with("right");
  Eigen::Vector3d offset = Offset(right ? MirrorJoint(j) : j);
  if (right) offset.x() = -offset.x();
  return kJointParents[j] < 0 ? offset : TestJointPosition(kJointParents[j]) + offset;
}

std::string WriteTestCharacter(const std::string& path, const TestCharacterSpec& spec) {
  const double unit = 1.0 / spec.root_scale;  // stored units per metre
  const auto stored = [&](Eigen::Vector3d p) {
    if (spec.face_minus_z) p = Eigen::Vector3d(-p.x(), p.y(), -p.z());
    return Eigen::Vector3d(p * unit);
  };
  tinygltf::Model m;
  m.asset.version = "2.0";
  m.buffers.emplace_back();

  // Nodes: 0 Armature (scaled root), 1 mesh, then one per joint.
  m.nodes.resize(2);
  m.nodes[0].name = "Armature";
  if (spec.root_scale != 1.0)
    m.nodes[0].scale = {spec.root_scale, spec.root_scale, spec.root_scale};
  m.nodes[0].children = {1};
  m.nodes[1].name = "Body";
  m.nodes[1].mesh = 0;
  std::map<int, std::string> name_of;
  for (const auto& [name, joint] : MixamoJointMap().entries) name_of.emplace(joint, name);
  std::vector<Eigen::Vector3d> heads;  // stored frame
  std::vector<int> joint_nodes;
  for (int j = 0; j <= kNumJoints; ++j) {  // j == kNumJoints: the unmapped SpineTwist
    tinygltf::Node n;
    const bool twist = j == kNumJoints;
    n.name = twist ? "mixamorig:SpineTwist" : "mixamorig:" + name_of.at(j);
    const int parent_joint = twist ? kSpine1 : kJointParents[j];
    const Eigen::Vector3d head = stored(
        twist ? TestJointPosition(kSpine1) + Eigen::Vector3d(0, 0.05, 0) : TestJointPosition(j));
    const Eigen::Vector3d parent_head =
        parent_joint >= 0 ? heads[parent_joint] : Eigen::Vector3d::Zero();
    const Eigen::Vector3d t = head - parent_head;
    n.translation = {t.x(), t.y(), t.z()};
    heads.push_back(head);
    const int index = static_cast<int>(m.nodes.size());
    joint_nodes.push_back(index);
    m.nodes[parent_joint >= 0 ? joint_nodes[parent_joint] : 0].children.push_back(index);
    m.nodes.push_back(n);
  }

  // Box skin, one quad of 4 split vertices per face.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {0, 4, 6, 2}, {1, 3, 7, 5}, {2, 6, 7, 3}};  // last: top (y = 1.2)
  std::vector<float> pos, weights;
  std::vector<uint16_t> joints;
  std::vector<uint32_t> indices;
  for (int q = 0; q < (spec.open_top ? 5 : 6); ++q) {
    const uint32_t base = static_cast<uint32_t>(pos.size() / 3);
    for (int c : quads[q]) {
      const Eigen::Vector3d p =
          stored({c & 1 ? 0.15 : -0.15, c & 2 ? 1.2 : 0.0, c & 4 ? 0.1 : -0.1});
      pos.insert(pos.end(), {float(p.x()), float(p.y()), float(p.z())});
      const bool upper = c & 2;
      joints.insert(joints.end(),
                    {uint16_t(upper ? kSpine1 : kPelvis), uint16_t(kNumJoints), 0, 0});
      weights.insert(weights.end(), {upper ? 0.5f : 1.0f, upper ? 0.5f : 0.0f, 0, 0});
    }
    indices.insert(indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  const int nv = static_cast<int>(pos.size() / 3);
  tinygltf::Primitive prim;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  prim.attributes["POSITION"] = AddAccessor(&m, pos, TINYGLTF_COMPONENT_TYPE_FLOAT,
                                            TINYGLTF_TYPE_VEC3, nv, TINYGLTF_TARGET_ARRAY_BUFFER);
  if (spec.skinned) {
    prim.attributes["JOINTS_0"] = AddAccessor(&m, joints, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                                              TINYGLTF_TYPE_VEC4, nv, TINYGLTF_TARGET_ARRAY_BUFFER);
    prim.attributes["WEIGHTS_0"] =
        AddAccessor(&m, weights, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, nv,
                    TINYGLTF_TARGET_ARRAY_BUFFER);
  }
  prim.indices =
      AddAccessor(&m, indices, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR,
                  static_cast<int>(indices.size()), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  // POSITION needs min/max per the specification.
  tinygltf::Accessor& pa = m.accessors[prim.attributes["POSITION"]];
  pa.minValues = {1e9, 1e9, 1e9};
  pa.maxValues = {-1e9, -1e9, -1e9};
  for (int v = 0; v < nv; ++v) {
    for (int c = 0; c < 3; ++c) {
      pa.minValues[c] = std::min<double>(pa.minValues[c], pos[3 * v + c]);
      pa.maxValues[c] = std::max<double>(pa.maxValues[c], pos[3 * v + c]);
    }
  }
  m.meshes.emplace_back();
  m.meshes[0].primitives.push_back(prim);

  if (spec.skinned) {
    std::vector<float> ibm;
    for (const Eigen::Vector3d& h : heads) {
      const float mat[16] = {
          1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, float(-h.x()), float(-h.y()), float(-h.z()), 1};
      ibm.insert(ibm.end(), mat, mat + 16);
    }
    tinygltf::Skin skin;
    skin.joints = joint_nodes;
    skin.skeleton = joint_nodes[0];
    skin.inverseBindMatrices = AddAccessor(&m, ibm, TINYGLTF_COMPONENT_TYPE_FLOAT,
                                           TINYGLTF_TYPE_MAT4, static_cast<int>(heads.size()), 0);
    m.bufferViews[m.accessors[skin.inverseBindMatrices].bufferView].target = 0;
    m.skins.push_back(skin);
    m.nodes[1].skin = 0;
  }
  tinygltf::Scene scene;
  scene.nodes = {0};
  m.scenes.push_back(scene);
  m.defaultScene = 0;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToFile(&m, path, true, true, false, spec.binary)) {
    return "tinygltf could not write " + path;
  }
  return "";
}

std::string TempDir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("aura_io_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

}  // namespace aura::testing
