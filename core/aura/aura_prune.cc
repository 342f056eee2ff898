#include "core/aura/aura_prune.h"

#include <algorithm>

#include "core/aura/skin_face_tets.h"
#include "core/geometry/tetrahedron.h"

namespace aura {

AuraMesh WithoutTets(const AuraMesh& aura, const std::vector<int>& tets,
                     std::vector<int>* source_rows) {
  std::vector<char> drop(aura.T.rows(), 0);
  for (int t : tets) drop[t] = 1;
  int kept_tets = 0;
  for (char d : drop) kept_tets += !d;
  // Skin rows always stay; a free vertex stays if a kept tet uses it.
  const int nv = aura.NumVertices(), ns = aura.num_skin_vertices;
  std::vector<char> used(nv, 0);
  for (int v = 0; v < ns; ++v) used[v] = 1;
  for (int t = 0; t < aura.T.rows(); ++t) {
    if (drop[t]) continue;
    for (int k = 0; k < 4; ++k) used[aura.T(t, k)] = 1;
  }
  std::vector<int> new_index(nv, -1);
  int kept_vertices = 0;
  if (source_rows) source_rows->clear();
  for (int v = 0; v < nv; ++v) {
    if (!used[v]) continue;
    new_index[v] = kept_vertices++;
    if (source_rows) source_rows->push_back(v);
  }

  AuraMesh out;
  out.num_skin_vertices = ns;
  out.pruned_tets = aura.pruned_tets + (static_cast<int>(aura.T.rows()) - kept_tets);
  out.V.resize(kept_vertices, 3);
  const bool has_distance = aura.rest_signed_distance.size() == nv;
  if (has_distance) out.rest_signed_distance.resize(kept_vertices);
  for (int v = 0; v < nv; ++v) {
    if (new_index[v] < 0) continue;
    out.V.row(new_index[v]) = aura.V.row(v);
    if (has_distance) out.rest_signed_distance[new_index[v]] = aura.rest_signed_distance[v];
  }
  out.T.resize(kept_tets, 4);
  for (int t = 0, row = 0; t < aura.T.rows(); ++t) {
    if (drop[t]) continue;
    for (int k = 0; k < 4; ++k) out.T(row, k) = new_index[aura.T(t, k)];
    ++row;
  }
  std::vector<int> outer;
  for (int f = 0; f < aura.outer_faces.rows(); ++f) {
    const bool kept = new_index[aura.outer_faces(f, 0)] >= 0 &&
                      new_index[aura.outer_faces(f, 1)] >= 0 &&
                      new_index[aura.outer_faces(f, 2)] >= 0;
    if (kept) outer.push_back(f);
  }
  out.outer_faces.resize(static_cast<Eigen::Index>(outer.size()), 3);
  for (size_t i = 0; i < outer.size(); ++i) {
    for (int k = 0; k < 3; ++k) out.outer_faces(i, k) = new_index[aura.outer_faces(outer[i], k)];
  }
  return out;
}

std::vector<int> TetsToPruneFor(const AuraMesh& aura, const TriMesh& skin,
                                const std::vector<int>& bad, int* on_skin_faces) {
  std::vector<char> skin_face(aura.NumTets(), 0);
  std::vector<int> apex(aura.NumTets(), -1);
  for (const SkinFaceTet& f : SkinFaceTets(aura, skin)) {
    if (f.tet < 0) continue;
    skin_face[f.tet] = 1;
    apex[f.tet] = aura.T(f.tet, f.apex);
  }
  const std::vector<std::vector<int>> vertex_tets = TetsAroundVertices(aura.T, aura.NumVertices());
  std::vector<int> out;
  int on_faces = 0;
  for (int t : bad) {
    if (!skin_face[t]) {
      out.push_back(t);
      continue;
    }
    ++on_faces;
    bool freed = false;
    if (const int v = apex[t]; v >= aura.num_skin_vertices) {
      for (int u : vertex_tets[v]) {
        if (!skin_face[u]) out.push_back(u), freed = true;
      }
    }
    if (!freed) out.push_back(t);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  if (on_skin_faces) *on_skin_faces = on_faces;
  return out;
}

}  // namespace aura
