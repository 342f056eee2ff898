#include "core/aura/aura_mesh.h"

#include <algorithm>
#include <array>
#include <limits>
#include <map>
#include <sstream>

#include "core/geometry/tetrahedron.h"

namespace aura {
namespace {


}  // namespace

TetMeshQuality MeasureTetMesh(const Vertices& V, const Tetrahedra& T) {
  TetMeshQuality q;
  q.min_signed_volume_m3 = q.min_dihedral_deg = std::numeric_limits<double>::infinity();
  q.max_signed_volume_m3 = -q.min_signed_volume_m3;
  for (int t = 0; t < T.rows(); ++t) {
    const Eigen::Vector3d a = V.row(T(t, 0)), b = V.row(T(t, 1)), c = V.row(T(t, 2)),
                          d = V.row(T(t, 3));
    const double vol = SignedVolume(a, b, c, d);
    q.min_signed_volume_m3 = std::min(q.min_signed_volume_m3, vol);
    q.max_signed_volume_m3 = std::max(q.max_signed_volume_m3, vol);
    q.num_nonpositive += vol <= 0;
    q.min_dihedral_deg = std::min(q.min_dihedral_deg, MinDihedralAngleDeg(a, b, c, d));
    q.max_radius_edge_ratio = std::max(q.max_radius_edge_ratio, RadiusEdgeRatio(a, b, c, d));
  }
  return q;
}

Triangles BoundaryFaces(const Tetrahedra& T) {
  // Opposite faces of a positive tet (a, b, c, d), counter-clockwise seen from outside.
  static constexpr int kFaces[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  std::map<FaceKey, std::pair<int, FaceKey>> count;  // sorted -> (uses, oriented)
  for (int t = 0; t < T.rows(); ++t)
    for (const auto& f : kFaces) {
      const FaceKey oriented = {T(t, f[0]), T(t, f[1]), T(t, f[2])};
      auto& e = count[SortedFaceKey(oriented[0], oriented[1], oriented[2])];
      ++e.first;
      e.second = oriented;
    }
  std::vector<FaceKey> faces;
  for (const auto& [key, e] : count)
    if (e.first == 1) faces.push_back(e.second);
  Triangles out(faces.size(), 3);
  for (size_t i = 0; i < faces.size(); ++i)
    out.row(i) << faces[i][0], faces[i][1], faces[i][2];
  return out;
}

std::string ValidateAuraMesh(const AuraMesh& aura, const TriMesh& skin, double min_volume_m3) {
  std::ostringstream err;
  const int ns = aura.num_skin_vertices;
  if (ns != skin.V.rows() || aura.V.rows() <= ns) {
    err << "num_skin_vertices " << ns << " vs skin " << skin.V.rows() << ", #V " << aura.V.rows();
    return err.str();
  }
  if (aura.V.topRows(ns) != skin.V) return "skin rows of V differ from the skin";
  for (int t = 0; t < aura.T.rows(); ++t) {
    const Eigen::Vector3d a = aura.V.row(aura.T(t, 0)), b = aura.V.row(aura.T(t, 1)),
                          c = aura.V.row(aura.T(t, 2)), d = aura.V.row(aura.T(t, 3));
    if (const double vol = SignedVolume(a, b, c, d); !(vol > min_volume_m3)) {
      err << "tet " << t << " signed volume " << vol << " m^3 <= " << min_volume_m3;
      return err.str();
    }
  }
  // The boundary of the tet region must be exactly skin (reversed: the region lies outside
  // the skin) plus outer_faces (as given), nothing more, so no Steiner point lies on either.
  std::map<FaceKey, FaceKey> expected;
  for (int f = 0; f < skin.F.rows(); ++f)
    expected[SortedFaceKey(skin.F(f, 0), skin.F(f, 1), skin.F(f, 2))] = {skin.F(f, 0), skin.F(f, 2),
                                                                  skin.F(f, 1)};
  for (int f = 0; f < aura.outer_faces.rows(); ++f) {
    const auto& o = aura.outer_faces;
    if (std::min({o(f, 0), o(f, 1), o(f, 2)}) < ns) return "an outer face uses a skin vertex";
    expected[SortedFaceKey(o(f, 0), o(f, 1), o(f, 2))] = {o(f, 0), o(f, 1), o(f, 2)};
  }
  // A pruned aura (pruned_tets > 0) may leave skin faces out and has the faces of its pruned
  // cavities besides; every outer face must still bound it.
  const bool pruned = aura.pruned_tets > 0;
  const Triangles boundary = BoundaryFaces(aura.T);
  if (!pruned && boundary.rows() != static_cast<int>(expected.size())) {
    err << "tet boundary has " << boundary.rows() << " faces, skin + outer surface "
        << expected.size() << " (Steiner points on a surface, or a surface not meshed)";
    return err.str();
  }
  int outer_found = 0;
  for (int f = 0; f < boundary.rows(); ++f) {
    const auto it = expected.find(SortedFaceKey(boundary(f, 0), boundary(f, 1), boundary(f, 2)));
    if (it == expected.end()) {
      if (pruned) continue;
      err << "boundary face " << boundary.row(f) << " is neither a skin nor an outer face";
      return err.str();
    }
    // Same cyclic order up to rotation means same orientation.
    const FaceKey& e = it->second;
    const bool same = (boundary(f, 0) == e[0] && boundary(f, 1) == e[1]) ||
                      (boundary(f, 0) == e[1] && boundary(f, 1) == e[2]) ||
                      (boundary(f, 0) == e[2] && boundary(f, 1) == e[0]);
    if (!same) {
      err << "boundary face " << boundary.row(f) << " has the wrong orientation";
      return err.str();
    }
    outer_found += std::min({boundary(f, 0), boundary(f, 1), boundary(f, 2)}) >= ns;
  }
  if (outer_found != aura.outer_faces.rows()) {
    err << outer_found << " of " << aura.outer_faces.rows() << " outer faces bound the tets";
    return err.str();
  }
  const size_t nv = aura.V.rows(), nt = aura.T.rows();
  if (aura.rest_signed_distance.size() != 0 && aura.rest_signed_distance.size() != aura.V.rows())
    return "rest_signed_distance size";
  if (aura.weights.NumVertices() != 0 && aura.weights.NumVertices() != aura.V.rows())
    return "weights size";
  if (!aura.vertex_part.empty() && aura.vertex_part.size() != nv) return "vertex_part size";
  if (!aura.tet_part.empty() && aura.tet_part.size() != nt) return "tet_part size";
  return "";
}

}  // namespace aura
