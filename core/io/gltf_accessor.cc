#include "core/io/gltf_accessor.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdint>
#include <cstring>

namespace aura {
namespace {

double ReadComponent(const unsigned char* p, int type, bool normalized) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float f;
      std::memcpy(&f, p, 4);
      return f;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return normalized ? *p / 255.0 : *p;
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const double v = static_cast<signed char>(*p);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      uint16_t s;
      std::memcpy(&s, p, 2);
      return normalized ? s / 65535.0 : s;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      int16_t s;
      std::memcpy(&s, p, 2);
      return normalized ? std::max(s / 32767.0, -1.0) : s;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      uint32_t u;
      std::memcpy(&u, p, 4);
      return u;
    }
    default:
      return 0;
  }
}

}  // namespace

Eigen::Matrix4d LocalFromNode(const tinygltf::Node& n) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  if (n.matrix.size() == 16) {
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m(r, c) = n.matrix[c * 4 + r];  // glTF is column-major
    return m;
  }
  Eigen::Affine3d a = Eigen::Affine3d::Identity();
  if (n.translation.size() == 3) a.translate(Eigen::Vector3d(n.translation.data()));
  if (n.rotation.size() == 4) {
    a.rotate(Eigen::Quaterniond(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2])
                 .normalized());
  }
  if (n.scale.size() == 3) a.scale(Eigen::Vector3d(n.scale.data()));
  return a.matrix();
}

// Reads accessor `index` as doubles, element after element. Returns "" or what is wrong.
std::string ReadAccessor(const tinygltf::Model& model, int index, std::vector<double>* out,
                         int* components) {
  if (index < 0 || index >= static_cast<int>(model.accessors.size())) {
    return "accessor " + std::to_string(index) + " does not exist";
  }
  const tinygltf::Accessor& a = model.accessors[index];
  const int size = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(a.componentType));
  *components = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type));
  const std::string what = "accessor " + std::to_string(index);
  if (size <= 0 || *components <= 0) return what + " has an unknown type";
  if (a.sparse.isSparse) return what + " is sparse, which is not supported";
  out->assign(a.count * *components, 0.0);
  if (a.bufferView < 0) return "";  // all zeros, per the specification
  if (a.bufferView >= static_cast<int>(model.bufferViews.size())) return what + ": bad view";
  const tinygltf::BufferView& view = model.bufferViews[a.bufferView];
  if (view.buffer < 0 || view.buffer >= static_cast<int>(model.buffers.size())) {
    return what + ": bad buffer";
  }
  const std::vector<unsigned char>& data = model.buffers[view.buffer].data;
  const size_t element = static_cast<size_t>(size) * *components;
  const size_t stride = view.byteStride ? view.byteStride : element;
  const size_t begin = view.byteOffset + a.byteOffset;
  if (a.count > 0 && (begin + stride * (a.count - 1) + element > data.size() ||
                      a.byteOffset + stride * (a.count - 1) + element > view.byteLength)) {
    return what + " reads past the end of its buffer (truncated or corrupt file)";
  }
  for (size_t i = 0; i < a.count; ++i) {
    for (int c = 0; c < *components; ++c) {
      (*out)[i * *components + c] =
          ReadComponent(&data[begin + i * stride + c * size], a.componentType, a.normalized);
    }
  }
  return "";
}

}  // namespace aura
