// Importing a rigged, skinned glTF 2.0 character (.glb or .gltf) as a Body on the canonical
// 52-joint skeleton.
//
// Output frame (joints.h): metres, +Y up, facing +Z, left at +X, lowest skin point at y = 0.
// glTF already prescribes metres and +Y up; the scene's node transforms are applied (see
// gltf_reader.h), so a file whose root node scales or rotates the rig is converted. Checked
// after that: a rig whose left joints lie at -X faces -Z and is turned 180 degrees about Y;
// the skin is shifted vertically to put its lowest point on y = 0; both are reported.
//
// Skin: the glTF vertices welded at identical positions (glTF splits vertices at normal and
// UV seams), then boundary loops of at most `max_hole_vertices` closed (mesh_repair.h). The
// Body's skin topology is this welded, closed one; report.welded_of_source maps each glTF
// vertex (primitives concatenated in file order) to its skin vertex; skin vertices keep the
// glTF order, so a seamless file keeps its numbering and added hole-centre vertices come
// last. A skin that is still not a closed 2-manifold is refused. Faces are flipped if the
// enclosed volume is negative.
//
// Weights: every source joint folds into its nearest mapped ancestor (weight_folding.h), then
// the four largest are kept (SparsifyWeights). Joint rest positions: the bone heads of the
// mapped source joints (skin_joint_mapping.h).
//
// Mass: enclosed volume times `density_kg_m3`; height: skin's max y - min y.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "absl/status/statusor.h"
#include "core/body/body.h"
#include "core/io/import_status.h"
#include "core/io/mesh_repair.h"
#include "core/io/skin_joint_mapping.h"

namespace aura {

struct ImportOptions {
  // Joint map: `joint_map` if set, else the map file `joint_map_file` if not empty, else
  // the built-in skinned-mesh map (MakeHuman, Mixamo) that covers the rig's names.
  const JointMap* joint_map = nullptr;
  std::string joint_map_file;
  std::string mesh_node;        // skinned mesh node to import; "" = the one with most vertices
  int max_hole_vertices = 100;  // boundary loops up to this many vertices are closed
  double density_kg_m3 = 1010;  // whole-body density for the mass
};

struct ImportReport {
  std::string file;
  std::string joint_table;        // name of the table used
  std::string joint_head_source;  // "head_m extras" or "inverse bind matrices"
  // (canonical joint name, source joint giving its position), in canonical order.
  std::vector<std::pair<std::string, std::string>> mapping;
  // Weighted source joints not in the table: "name -> canonical (summed weight)".
  std::vector<std::string> folded;
  int source_vertices = 0;  // glTF vertices, all primitives
  int source_triangles = 0;
  int vertices_welded = 0;  // glTF vertices merged into an identical earlier one
  int vertices_unused = 0;  // glTF vertices no triangle uses (dropped)
  int triangles_degenerate = 0;
  HoleFillReport holes;
  std::vector<int> welded_of_source;  // skin vertex of each glTF vertex, -1 if dropped
  double volume_m3 = 0;
  std::vector<std::string> warnings;

  // Multi-line human-readable summary for logs.
  std::string Summary() const;
};

struct ImportedCharacter {
  Body body;
  ImportReport report;
};
using ImportResult = absl::StatusOr<ImportedCharacter>;

// Never throws; errors name the file and what to do (import_status.h).
ImportResult ImportGltfCharacter(const std::string& path, const ImportOptions& options = {});

}  // namespace aura
