#include "core/io/mesh_repair.h"

#include <array>
#include <map>

#include "core/geometry/mesh_topology.h"

namespace aura {

WeldResult WeldVertices(const TriMesh& mesh) {
  WeldResult out;
  const int num_original = static_cast<int>(mesh.V.rows());
  out.welded_of_original.assign(num_original, -1);
  std::vector<bool> used(num_original, false);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    for (int c = 0; c < 3; ++c) used[mesh.F(f, c)] = true;
  }
  // Welded vertices keep the original order (a file without seams keeps its numbering, so
  // vertex i stays vertex i of the source). Keyed on exact coordinates: a seam duplicate is
  // a copy of the same float triple.
  std::map<std::array<double, 3>, int> index_of_position;
  std::vector<int> kept;  // original index of each welded vertex
  for (int v = 0; v < num_original; ++v) {
    if (!used[v]) {
      ++out.vertices_unused;
      continue;
    }
    const std::array<double, 3> key = {mesh.V(v, 0) + 0.0, mesh.V(v, 1) + 0.0, mesh.V(v, 2) + 0.0};
    const auto [it, inserted] = index_of_position.emplace(key, static_cast<int>(kept.size()));
    if (inserted) {
      kept.push_back(v);
    } else {
      ++out.vertices_merged;
    }
    out.welded_of_original[v] = it->second;
  }
  std::vector<std::array<int, 3>> faces;
  faces.reserve(mesh.F.rows());
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    std::array<int, 3> face;
    for (int c = 0; c < 3; ++c) face[c] = out.welded_of_original[mesh.F(f, c)];
    if (face[0] == face[1] || face[1] == face[2] || face[2] == face[0]) {
      ++out.triangles_degenerate;
      continue;
    }
    faces.push_back(face);
  }
  out.mesh.V.resize(static_cast<Eigen::Index>(kept.size()), 3);
  for (size_t i = 0; i < kept.size(); ++i) out.mesh.V.row(i) = mesh.V.row(kept[i]);
  out.mesh.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (size_t f = 0; f < faces.size(); ++f) {
    out.mesh.F.row(f) << faces[f][0], faces[f][1], faces[f][2];
  }
  return out;
}

Eigen::MatrixXd WeldRows(const Eigen::MatrixXd& per_original, const WeldResult& weld) {
  const Eigen::Index n = weld.mesh.V.rows();
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(n, per_original.cols());
  Eigen::VectorXd count = Eigen::VectorXd::Zero(n);
  for (size_t v = 0; v < weld.welded_of_original.size(); ++v) {
    const int w = weld.welded_of_original[v];
    if (w < 0) continue;
    out.row(w) += per_original.row(static_cast<Eigen::Index>(v));
    count(w) += 1;
  }
  for (Eigen::Index w = 0; w < n; ++w) {
    if (count(w) > 0) out.row(w) /= count(w);
  }
  return out;
}

HoleFillReport CloseHoles(int max_loop_vertices, TriMesh* mesh, Eigen::MatrixXd* dense_weights) {
  HoleFillReport report;
  std::vector<std::array<int, 3>> new_faces;
  std::vector<Eigen::RowVector3d> new_vertices;
  std::vector<Eigen::RowVectorXd> new_weights;
  const Eigen::Index num_vertices = mesh->V.rows();
  for (const std::vector<int>& loop : BoundaryLoops(*mesh)) {
    const int n = static_cast<int>(loop.size());
    if (n < 3 || n > max_loop_vertices) {
      report.skipped_loop_sizes.push_back(n);
      continue;
    }
    // BoundaryLoops runs the way the rim faces do, so the patch runs the loop reversed.
    if (n == 3) {
      new_faces.push_back({loop[2], loop[1], loop[0]});
    } else {
      const int center = static_cast<int>(num_vertices + new_vertices.size());
      Eigen::RowVector3d c = Eigen::RowVector3d::Zero();
      Eigen::RowVectorXd w = Eigen::RowVectorXd::Zero(dense_weights->cols());
      for (const int v : loop) {
        c += mesh->V.row(v);
        w += dense_weights->row(v);
      }
      new_vertices.push_back(c / n);
      new_weights.push_back(w / n);
      for (int i = 0; i < n; ++i) new_faces.push_back({center, loop[(i + 1) % n], loop[i]});
    }
    ++report.holes_closed;
    report.closed_loop_sizes.push_back(n);
  }
  report.vertices_added = static_cast<int>(new_vertices.size());
  report.triangles_added = static_cast<int>(new_faces.size());
  if (new_faces.empty()) return report;

  const Eigen::Index old_faces = mesh->F.rows();
  mesh->V.conservativeResize(num_vertices + report.vertices_added, 3);
  dense_weights->conservativeResize(num_vertices + report.vertices_added, Eigen::NoChange);
  for (int i = 0; i < report.vertices_added; ++i) {
    mesh->V.row(num_vertices + i) = new_vertices[i];
    dense_weights->row(num_vertices + i) = new_weights[i];
  }
  mesh->F.conservativeResize(old_faces + report.triangles_added, 3);
  for (int i = 0; i < report.triangles_added; ++i) {
    mesh->F.row(old_faces + i) << new_faces[i][0], new_faces[i][1], new_faces[i][2];
  }
  return report;
}

}  // namespace aura
