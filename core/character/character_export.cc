#include "core/character/character_export.h"

#include <fstream>

#include <nlohmann/json.hpp>

#include "absl/strings/str_cat.h"
#include "core/geometry/obj_writer.h"

namespace aura {
namespace {

absl::Status Open(const std::string& path, std::ofstream* out) {
  out->open(path, std::ios::trunc);
  if (!*out) return absl::UnavailableError(absl::StrCat("cannot write ", path));
  out->precision(9);
  return absl::OkStatus();
}

absl::Status Close(const std::string& path, std::ofstream* out) {
  out->close();
  if (out->fail()) return absl::UnavailableError(absl::StrCat("write failed: ", path));
  return absl::OkStatus();
}

}  // namespace

absl::Status ExportCharacter(const CharacterModel& m, const std::string& prefix,
                             std::vector<std::string>* written) {
  std::ofstream out;
  const std::string obj = prefix + ".skin.obj";
  if (auto s = Open(obj, &out); !s.ok()) return s;
  WriteObj(m.body.skin, out, absl::StrCat(m.body.name, " rest skin, metres, +Y up, facing +Z"));
  if (auto s = Close(obj, &out); !s.ok()) return s;
  written->push_back(obj);

  // TetGen's formats, 0-based: "<#points> 3 <#attributes> <#boundary markers>"; the one
  // attribute is the rest distance from the skin, the marker 1 flags skin vertices.
  const std::string node = prefix + ".aura.node";
  if (auto s = Open(node, &out); !s.ok()) return s;
  out << m.aura.NumVertices() << " 3 1 1\n";
  for (int v = 0; v < m.aura.NumVertices(); ++v) {
    out << v << ' ' << m.aura.V(v, 0) << ' ' << m.aura.V(v, 1) << ' ' << m.aura.V(v, 2) << ' '
        << (m.aura.rest_signed_distance.size() > v ? m.aura.rest_signed_distance[v] : 0.0) << ' '
        << (v < m.aura.num_skin_vertices ? 1 : 0) << '\n';
  }
  if (auto s = Close(node, &out); !s.ok()) return s;
  written->push_back(node);

  // One region attribute per tetrahedron: its body part.
  const std::string ele = prefix + ".aura.ele";
  if (auto s = Open(ele, &out); !s.ok()) return s;
  out << m.aura.NumTets() << " 4 1\n";
  for (int t = 0; t < m.aura.NumTets(); ++t) {
    out << t << ' ' << m.aura.T(t, 0) << ' ' << m.aura.T(t, 1) << ' ' << m.aura.T(t, 2) << ' '
        << m.aura.T(t, 3) << ' '
        << (t < static_cast<int>(m.aura.tet_part.size()) ? int{m.aura.tet_part[t]} : 0) << '\n';
  }
  if (auto s = Close(ele, &out); !s.ok()) return s;
  written->push_back(ele);

  nlohmann::json joints = nlohmann::json::array();
  for (int j = 0; j < kNumJoints; ++j) {
    const auto p = m.body.skeleton.rest_positions.row(j);
    joints.push_back({{"index", j},
                      {"name", kJointNames[j]},
                      {"parent", kJointParents[j]},
                      {"rest_position_m", {p(0), p(1), p(2)}},
                      {"bone_length_m", m.body.skeleton.BoneLength(j)}});
  }
  const nlohmann::json skeleton = {
      {"character", m.body.name},
      {"convention", "metres, +Y up, right-handed, facing +Z, left at +X; rest rotations identity"},
      {"joints", joints}};
  const std::string json = prefix + ".skeleton.json";
  if (auto s = Open(json, &out); !s.ok()) return s;
  out << skeleton.dump(2) << '\n';
  if (auto s = Close(json, &out); !s.ok()) return s;
  written->push_back(json);
  return absl::OkStatus();
}

}  // namespace aura
