// Low-level glTF reading helpers over a parsed tinygltf::Model. Internal to the io area.
#pragma once

#include <tiny_gltf.h>

#include <Eigen/Core>
#include <string>
#include <vector>

namespace aura {

// A node's local transform (parent_from_node): its `matrix`, else T * R * S.
Eigen::Matrix4d LocalFromNode(const tinygltf::Node& node);

// Reads accessor `index` as doubles, element after element, `*components` per element
// (normalized integer types mapped to [0, 1] or [-1, 1]). Bounds-checked against the buffer
// view and buffer, so a truncated file cannot be read past its end. Returns "" on success,
// else what is wrong (for an error message).
std::string ReadAccessor(const tinygltf::Model& model, int index, std::vector<double>* out,
                         int* components);

}  // namespace aura
