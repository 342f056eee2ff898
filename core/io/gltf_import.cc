#include "core/io/gltf_import.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "core/geometry/mesh_topology.h"
#include "core/io/gltf_reader.h"
#include "core/io/weight_folding.h"

namespace aura {
namespace {

absl::StatusOr<JointMapping> ChooseMapping(const GltfSkinnedMesh& src, const ImportOptions& options,
                                           const std::string& path) {
  absl::StatusOr<JointMapping> mapping;
  if (options.joint_map != nullptr) {
    mapping = ResolveJointMap(*options.joint_map, src.joint_names);
  } else if (!options.joint_map_file.empty()) {
    absl::StatusOr<JointMap> map = ReadJointMapFile(options.joint_map_file);
    if (!map.ok()) {  // the message names the map file
      return ImportError(
          absl::IsNotFound(map.status()) ? ImportFailure::kNotFound : ImportFailure::kInvalidFile,
          "", std::string(map.status().message()));
    }
    mapping = ResolveJointMap(*map, src.joint_names);
  } else {
    mapping = DetectJointMap(src.joint_names);
  }
  if (!mapping.ok()) {
    return ImportError(ImportFailureOf(mapping.status()).value_or(ImportFailure::kUnmappedRig),
                       path, std::string(mapping.status().message()));
  }
  return mapping;
}

// Puts the character into the canonical frame: left side at +X, lowest point on y = 0.
void Canonicalise(Body* body, ImportReport* report) {
  JointPositions& J = body->skeleton.rest_positions;
  const double left_minus_right =
      (J(kLeftShoulder, 0) + J(kLeftHip, 0)) - (J(kRightShoulder, 0) + J(kRightHip, 0));
  const double left_dz =
      (J(kLeftShoulder, 2) + J(kLeftHip, 2)) - (J(kRightShoulder, 2) + J(kRightHip, 2));
  if (std::abs(left_dz) > std::abs(left_minus_right)) {
    report->warnings.push_back(
        "the character's left-right axis is along Z, not X: it faces "
        "+-X; rotate it to face +Z in the source");
  } else if (left_minus_right < 0) {
    // Facing -Z: a half turn about +Y maps (x, z) to (-x, -z), keeping the frame right-handed.
    body->skin.V.col(0) *= -1;
    body->skin.V.col(2) *= -1;
    J.col(0) *= -1;
    J.col(2) *= -1;
    report->warnings.push_back("character faced -Z; turned 180 degrees about +Y to face +Z");
  }
  if (!(J(kHead, 1) > J(kNeck, 1) && J(kNeck, 1) > J(kPelvis, 1) &&
        J(kPelvis, 1) > J(kLeftAnkle, 1))) {
    report->warnings.push_back(
        "ankle < pelvis < neck < head does not hold along +Y: the file "
        "may not be Y-up or the joint map may be wrong");
  }
  const double min_y = body->skin.V.col(1).minCoeff();
  if (std::abs(min_y) > 1e-4) {
    body->skin.V.col(1).array() -= min_y;
    J.col(1).array() -= min_y;
    char buf[96];
    std::snprintf(buf, sizeof buf, "shifted by %.4f m along y to put the soles on y = 0", -min_y);
    report->warnings.push_back(buf);
  }
}

}  // namespace

ImportResult ImportGltfCharacter(const std::string& path, const ImportOptions& options) {
  absl::StatusOr<GltfSkinnedMesh> read = ReadGltfSkinnedMesh(path, options.mesh_node);
  if (!read.ok()) return read.status();
  GltfSkinnedMesh& src = *read;
  absl::StatusOr<JointMapping> mapping_or = ChooseMapping(src, options, path);
  if (!mapping_or.ok()) return mapping_or.status();
  const JointMapping& mapping = *mapping_or;

  ImportedCharacter out;
  ImportReport& report = out.report;
  report.file = path;
  report.joint_table = mapping.table_name;
  report.joint_head_source = src.joint_head_source;
  report.warnings = src.warnings;
  report.source_vertices = static_cast<int>(src.mesh.V.rows());
  report.source_triangles = static_cast<int>(src.mesh.F.rows());
  for (int j = 0; j < kNumJoints; ++j) {
    report.mapping.emplace_back(kJointNames[j], src.joint_names[mapping.position_source[j]]);
  }

  // Weights: fold, per glTF vertex, then average over welded duplicates.
  const std::vector<int> target = FoldTargets(src.joint_parents, mapping.canonical_of_source);
  for (const FoldedJoint& f : FoldedJoints(src.influence_joints, src.influence_weights,
                                           mapping.canonical_of_source, target)) {
    std::ostringstream s;
    s << src.joint_names[f.source_joint] << " -> " << kJointNames[f.canonical_joint] << " ("
      << f.total_weight << ")";
    report.folded.push_back(s.str());
  }
  // A mapped joint whose nearest mapped ancestor is not its canonical parent: the table
  // disagrees with the rig's hierarchy, so folded weights may land on unexpected joints.
  for (int c = 1; c < kNumJoints; ++c) {
    const int parent = src.joint_parents[mapping.position_source[c]];
    const int got = parent >= 0 ? target[parent] : kPelvis;
    if (got != kJointParents[c]) {
      report.warnings.push_back(std::string("hierarchy: ") + std::string(kJointNames[c]) +
                                "'s nearest mapped ancestor is " + std::string(kJointNames[got]) +
                                ", not its canonical parent");
    }
  }
  const Eigen::MatrixXd dense_source =
      FoldDenseWeights(src.influence_joints, src.influence_weights, target);

  WeldResult weld = WeldVertices(src.mesh);
  report.vertices_welded = weld.vertices_merged;
  report.vertices_unused = weld.vertices_unused;
  report.triangles_degenerate = weld.triangles_degenerate;
  Eigen::MatrixXd dense = WeldRows(dense_source, weld);
  report.welded_of_source = std::move(weld.welded_of_original);
  Body& body = out.body;
  body.skin = std::move(weld.mesh);
  report.holes = CloseHoles(options.max_hole_vertices, &body.skin, &dense);

  const MeshTopologyReport topo = AnalyzeTopology(body.skin);
  if (!topo.closed_manifold()) {
    std::ostringstream s;
    s << "skin is not a closed 2-manifold after welding " << report.vertices_welded
      << " vertices and closing " << report.holes.holes_closed << " holes: " << topo.boundary_edges
      << " boundary edges, " << topo.nonmanifold_edges << " non-manifold edges, "
      << topo.inconsistent_edges << " inconsistently oriented edges, " << topo.nonmanifold_vertices
      << " non-manifold vertices";
    if (!report.holes.skipped_loop_sizes.empty()) {
      s << "; " << report.holes.skipped_loop_sizes.size() << " holes larger than "
        << options.max_hole_vertices << " vertices were left open (largest "
        << *std::max_element(report.holes.skipped_loop_sizes.begin(),
                             report.holes.skipped_loop_sizes.end())
        << "; raise max_hole_vertices or close them in the source)";
    }
    return ImportError(ImportFailure::kNotClosed, path, s.str());
  }
  if (topo.components != 1) {
    report.warnings.push_back("skin has " + std::to_string(topo.components) + " components");
  }
  report.volume_m3 = EnclosedVolume(body.skin);
  if (report.volume_m3 < 0) {
    body.skin.F.col(1).swap(body.skin.F.col(2));
    report.volume_m3 = -report.volume_m3;
    report.warnings.push_back("faces were oriented inward; flipped them");
  }

  for (int j = 0; j < kNumJoints; ++j) {
    body.skeleton.rest_positions.row(j) = src.joint_heads[mapping.position_source[j]].transpose();
  }
  Canonicalise(&body, &report);
  body.name = std::filesystem::path(path).stem().string();
  body.weights = SparsifyWeights(dense);
  body.height_m = body.skin.V.col(1).maxCoeff() - body.skin.V.col(1).minCoeff();
  body.mass_kg = report.volume_m3 * options.density_kg_m3;
  if (body.height_m < 0.3 || body.height_m > 3.0) {
    report.warnings.push_back("height " + std::to_string(body.height_m) +
                              " m is implausible for a person: check the file's units");
  }
  return out;
}

std::string ImportReport::Summary() const {
  std::ostringstream s;
  s << file << ": table " << joint_table << " (heads from " << joint_head_source << "), "
    << folded.size() << " joints folded; " << source_vertices << " glTF vertices, "
    << source_triangles << " triangles; " << vertices_welded << " welded, " << vertices_unused
    << " unused, " << triangles_degenerate << " degenerate triangles dropped; "
    << holes.holes_closed << " holes closed (+" << holes.vertices_added << " vertices, +"
    << holes.triangles_added << " triangles); volume " << volume_m3 * 1000 << " L";
  for (const std::string& w : warnings) s << "\n  warning: " << w;
  return s.str();
}

}  // namespace aura
